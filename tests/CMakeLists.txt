# One QtTest executable per test class, registered with CTest.
# Label "core" marks the suites the sanitizer preset runs (target core_tests builds them).
add_custom_target(core_tests)
add_custom_target(devices_tests) # label devices: what the asan and tsan presets add

# sare_add_qtest(NAME SOURCES a.cpp ... LIBS lib ... [LABEL core|devices|physics|ui|app] [TIMEOUT s] [NEEDS_CLI])
# NEEDS_CLI (implied by LABEL app): the test runs the built `sare` binary (SARE_CLI_PATH).
function(sare_add_qtest name)
  cmake_parse_arguments(T "NEEDS_CLI" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL core)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test sare_build_flags ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    SARE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    SARE_CLI_PATH="$<TARGET_FILE:sare>")
  if(T_NEEDS_CLI OR T_LABEL STREQUAL "app")
    add_dependencies(${name} sare)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  # Audit keys of the databases a test makes go to the build tree, never the user's own folder
  # (a test that needs its own sets SARE_AUDIT_KEY_DIR itself).
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;SARE_AUDIT_KEY_DIR=${CMAKE_BINARY_DIR}/test-audit-keys")
  if(T_LABEL STREQUAL "core")
    add_dependencies(core_tests ${name})
  elseif(T_LABEL STREQUAL "devices")
    add_dependencies(devices_tests ${name})
  endif()
endfunction()

add_subdirectory(model)
add_subdirectory(emg)
add_subdirectory(storage)
add_subdirectory(control)
add_subdirectory(fitting)
add_subdirectory(trial)
add_subdirectory(report)
add_subdirectory(devices)
add_subdirectory(app)
add_subdirectory(study)
add_subdirectory(fuzzregressions)
add_subdirectory(socketcan)
if(SARE_BUILD_GUI)
  add_subdirectory(ui)
endif()
