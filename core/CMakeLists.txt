# core: Qt Core (+ Sql) + Eigen + EDFlib. No Gui, no Widgets, no SerialBus.
# One static library per subfolder so each part builds and tests on its own;
# sare_core gathers them for the layers above.
function(sare_core_library name)
  cmake_parse_arguments(L "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Qt6::Core ${L_LIBS} PRIVATE sare_build_flags)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(model)
add_subdirectory(emg)
add_subdirectory(storage)
add_subdirectory(control)
add_subdirectory(fitting)
add_subdirectory(trial)
add_subdirectory(report)
add_subdirectory(trialdb)
add_subdirectory(study)

add_library(sare_core INTERFACE)
target_link_libraries(sare_core INTERFACE sare_model sare_emg sare_storage sare_control
                                          sare_fitting sare_fitting_store sare_trial sare_report sare_trialdb sare_study)
