cmake_minimum_required(VERSION 3.25)
project(SareStudio VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Operator, trial and analysis software for the SARE soft spine exosuit")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)

# ccache, when installed, makes a rebuild of the same sources (another preset of the same tree,
# a second clone, CI after a session on the same machine) a cache hit; SARE_CCACHE=OFF turns it off.
option(SARE_CCACHE "Compile through ccache when it is installed" ON)
find_program(SARE_CCACHE_PROGRAM ccache)
if(SARE_CCACHE AND SARE_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # Paths below the source tree hashed relative to it, so another clone's build hits the cache.
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CMAKE_COMMAND};-E;env;CCACHE_BASEDIR=${CMAKE_SOURCE_DIR};CCACHE_NOHASHDIR=1;${SARE_CCACHE_PROGRAM}")
endif()

# CI sets CI=true: there every warning fails the build.
if(DEFINED ENV{CI} AND "$ENV{CI}")
  set(_sare_werror_default ON)
else()
  set(_sare_werror_default OFF)
endif()
option(SARE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ${_sare_werror_default})
option(SARE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SARE_SANITIZE_THREAD "Build with ThreadSanitizer (the tsan preset)" OFF)
option(SARE_BUILD_GUI "Build the sare_ui library and the sare-studio GUI" ON)
option(SARE_BUILD_TESTS "Build the QtTest suites" ON)
# libFuzzer harnesses in fuzz/ (clang only, see the fuzz preset); the project's own
# libraries then carry coverage instrumentation, ASan and UBSan.
option(SARE_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; use with SARE_BUILD_GUI=OFF)" OFF)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Sql Network SerialBus Test)
if(SARE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets PrintSupport Concurrent)
  # Qwt for Qt 6: the system's, or the static one scripts/build-qwt.sh built (docs/building.md).
  list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
  find_package(Qwt 6.2 REQUIRED)
  message(STATUS "Qwt ${Qwt_VERSION}: ${QWT_LIBRARY}")
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_library(EDFLIB_LIBRARY NAMES edf REQUIRED)
find_path(EDFLIB_INCLUDE_DIR edflib.h REQUIRED)
add_library(edflib::edflib UNKNOWN IMPORTED)
set_target_properties(edflib::edflib PROPERTIES IMPORTED_LOCATION "${EDFLIB_LIBRARY}"
                                                INTERFACE_INCLUDE_DIRECTORIES "${EDFLIB_INCLUDE_DIR}")

# Warnings and sanitizers apply to the project's own targets through this interface.
add_library(sare_build_flags INTERFACE)
target_compile_options(sare_build_flags INTERFACE -Wall -Wextra -Wpedantic)
if(SARE_WARNINGS_AS_ERRORS)
  target_compile_options(sare_build_flags INTERFACE -Werror)
endif()
# GCC 12 at -O3 reports -Wrestrict inside libstdc++ for "literal" + std::string
# (GCC bug 105329, fixed in 13): a false positive we cannot fix in our code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sare_build_flags INTERFACE -Wno-restrict)
endif()
if(SARE_SANITIZE_THREAD)
  # GCC warns that TSan does not model std::atomic_thread_fence (LiveSignalBuffer's seqlock);
  # its slots are atomics, which TSan does see, so the warning is not an error here.
  target_compile_options(sare_build_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer -Wno-tsan)
  target_link_options(sare_build_flags INTERFACE -fsanitize=thread)
endif()
if(SARE_SANITIZE)
  target_compile_options(sare_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                    -fno-sanitize-recover=undefined)
  target_link_options(sare_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(SARE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SARE_BUILD_FUZZERS needs clang (libFuzzer): cmake --preset fuzz")
  endif()
  target_compile_options(sare_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(sare_build_flags INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(sare_build_flags INTERFACE
                                                      SARE_VERSION="${PROJECT_VERSION}")
# SARE_GIT_COMMIT and SARE_VERSION_FULL, in the generated header SareVersion.h.
include(packaging/Version.cmake)

add_subdirectory(resources)
add_subdirectory(core)
add_subdirectory(devices)
if(SARE_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(benchmarks)
if(SARE_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(SARE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(packaging/CPackConfig.cmake)
