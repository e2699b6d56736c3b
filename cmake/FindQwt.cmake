# Qwt for Qt 6 (docs/building.md, "Qwt"): the system's where it has one (libqwt-qt6-dev on
# distributions newer than Debian 12), else the static build scripts/build-qwt.sh keeps in the
# user's cache. Defines the imported target Qwt::Qwt and Qwt_VERSION.
#
# Hints: SARE_QWT_ROOT (a prefix with include/ and lib/), else the environment's SARE_QWT_CACHE,
# XDG_CACHE_HOME or HOME, as the script uses them.

set(_qwt_cache "")
if(DEFINED ENV{SARE_QWT_CACHE})
  set(_qwt_cache "$ENV{SARE_QWT_CACHE}")
elseif(DEFINED ENV{XDG_CACHE_HOME})
  set(_qwt_cache "$ENV{XDG_CACHE_HOME}/sare-studio")
elseif(DEFINED ENV{HOME})
  set(_qwt_cache "$ENV{HOME}/.cache/sare-studio")
endif()

# The system's first: a library named for Qt 6 (Debian's libqwt-qt6.so) is never a Qt 5 build.
if(NOT SARE_QWT_ROOT)
  find_library(QWT_LIBRARY NAMES qwt-qt6)
  if(QWT_LIBRARY)
    find_path(QWT_INCLUDE_DIR qwt_plot.h PATH_SUFFIXES qwt-qt6 qwt6-qt6 qwt)
    set(_qwt_static FALSE)
  endif()
endif()
if(NOT QWT_LIBRARY)
  if(NOT SARE_QWT_ROOT AND _qwt_cache)
    file(GLOB _qwt_prefixes LIST_DIRECTORIES true "${_qwt_cache}/qwt-*-qt${Qt6_VERSION}")
    foreach(_p IN LISTS _qwt_prefixes)
      if(EXISTS "${_p}/.complete")
        set(SARE_QWT_ROOT "${_p}")
      endif()
    endforeach()
  endif()
  if(SARE_QWT_ROOT)
    find_library(QWT_LIBRARY NAMES qwt PATHS "${SARE_QWT_ROOT}/lib" NO_DEFAULT_PATH)
    find_path(QWT_INCLUDE_DIR qwt_plot.h PATHS "${SARE_QWT_ROOT}/include" NO_DEFAULT_PATH)
    set(_qwt_static TRUE)
  endif()
endif()

if(QWT_INCLUDE_DIR AND EXISTS "${QWT_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${QWT_INCLUDE_DIR}/qwt_global.h" _qwt_version_line REGEX "define[ \t]+QWT_VERSION_STR")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_version_line}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt
  REQUIRED_VARS QWT_LIBRARY QWT_INCLUDE_DIR
  VERSION_VAR Qwt_VERSION
  REASON_FAILURE_MESSAGE "no Qt 6 Qwt on this machine: scripts/setup-debian.sh builds one from Debian's source (scripts/build-qwt.sh), or pass -DSARE_QWT_ROOT=PREFIX")

if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  if(_qwt_static)
    # A static Qwt brings its Qt dependencies with it (qwtconfig.pri: plot and widgets only).
    find_package(Qt6 REQUIRED COMPONENTS Widgets PrintSupport Concurrent)
    add_library(Qwt::Qwt STATIC IMPORTED)
    set_target_properties(Qwt::Qwt PROPERTIES
      INTERFACE_LINK_LIBRARIES "Qt6::Widgets;Qt6::PrintSupport;Qt6::Concurrent")
  else()
    add_library(Qwt::Qwt UNKNOWN IMPORTED)
    set_target_properties(Qwt::Qwt PROPERTIES INTERFACE_COMPILE_DEFINITIONS QWT_DLL)
  endif()
  # SYSTEM: Qwt's headers are not held to this project's warning flags.
  set_target_properties(Qwt::Qwt PROPERTIES IMPORTED_LOCATION "${QWT_LIBRARY}"
                                            INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${QWT_INCLUDE_DIR}"
                                            INTERFACE_INCLUDE_DIRECTORIES "${QWT_INCLUDE_DIR}")
endif()
mark_as_advanced(QWT_LIBRARY QWT_INCLUDE_DIR)
