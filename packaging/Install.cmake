# What the package installs besides the two programs (app/CMakeLists.txt):
# licence, changelog, man pages, icon, desktop entry, AppStream metainfo, and the
# systemd-networkd file that brings can0 up. Included from CPackConfig.cmake, after
# the targets exist. Man pages and PNG icons are generated at build time, with
# help2man and rsvg-convert (scripts/setup-debian.sh installs both).

include(GNUInstallDirs)
set(_sare_pkg_dir "${CMAKE_CURRENT_LIST_DIR}")
set(_sare_gen_dir "${PROJECT_BINARY_DIR}/packaging")
set(_sare_doc_dir "${CMAKE_INSTALL_DATAROOTDIR}/doc/sare-studio")
file(MAKE_DIRECTORY "${_sare_gen_dir}/man" "${_sare_gen_dir}/icons")
set(_sare_generated)

# The Debian changelog, compressed as Debian Policy 12.7 wants (-n: no name or
# time stamp inside, so the package is reproducible). Its top entry must name
# this version.
file(STRINGS "${_sare_pkg_dir}/changelog" _sare_changelog_head LIMIT_COUNT 1)
if(NOT _sare_changelog_head MATCHES "^sare-studio \\(${PROJECT_VERSION}\\) ")
  message(WARNING "packaging/changelog: the top entry is not for version ${PROJECT_VERSION}")
endif()
find_program(SARE_GZIP gzip REQUIRED)
add_custom_command(OUTPUT "${_sare_gen_dir}/changelog.gz"
                   COMMAND "${CMAKE_COMMAND}" -E copy "${_sare_pkg_dir}/changelog" "${_sare_gen_dir}/changelog"
                   COMMAND "${SARE_GZIP}" -9nf "${_sare_gen_dir}/changelog"
                   DEPENDS "${_sare_pkg_dir}/changelog"
                   COMMENT "Compressing the Debian changelog" VERBATIM)
list(APPEND _sare_generated "${_sare_gen_dir}/changelog.gz")
install(FILES "${_sare_pkg_dir}/copyright" "${_sare_pkg_dir}/README-CAN.md" DESTINATION "${_sare_doc_dir}")
install(FILES "${_sare_gen_dir}/changelog.gz" DESTINATION "${_sare_doc_dir}")

# Man pages from each program's --help, with packaging/man/*.h2m adding the sections
# --help lacks. help2man runs the program by its bare name from PATH so the usage
# line says "sare-studio", not the build path; the GUI needs no display for --help
# with the offscreen platform. --version-string keeps the commit out of the page.
# Skipped in sanitizer builds, which are never packaged.
find_program(SARE_HELP2MAN help2man)
set(_sare_man_programs sare)
if(TARGET sare-studio)
  list(APPEND _sare_man_programs sare-studio)
endif()
if(SARE_HELP2MAN AND NOT SARE_SANITIZE)
  foreach(_prog IN LISTS _sare_man_programs)
    set(_page "${_sare_gen_dir}/man/${_prog}.1")
    add_custom_command(OUTPUT "${_page}.gz"
                       COMMAND "${CMAKE_COMMAND}" -E env "PATH=$<TARGET_FILE_DIR:${_prog}>:/usr/bin:/bin"
                               QT_QPA_PLATFORM=offscreen "XDG_RUNTIME_DIR=${_sare_gen_dir}/runtime"
                               "${SARE_HELP2MAN}" --no-info --section=1
                               "--version-string=${PROJECT_VERSION}"
                               "--include=${_sare_pkg_dir}/man/${_prog}.h2m"
                               "--output=${_page}" ${_prog}
                       COMMAND "${SARE_GZIP}" -9nf "${_page}"
                       DEPENDS ${_prog} "${_sare_pkg_dir}/man/${_prog}.h2m"
                       COMMENT "Writing the ${_prog}(1) man page with help2man" VERBATIM)
    list(APPEND _sare_generated "${_page}.gz")
    install(FILES "${_page}.gz" DESTINATION "${CMAKE_INSTALL_MANDIR}/man1")
  endforeach()
  file(MAKE_DIRECTORY "${_sare_gen_dir}/runtime")
  file(CHMOD "${_sare_gen_dir}/runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
elseif(NOT SARE_SANITIZE)
  message(WARNING "help2man not found: the package will have no man pages (scripts/setup-debian.sh)")
endif()

# CPACK_STRIP_FILES runs a plain `strip`; also drop the .comment and .note sections
# as dh_strip does (lintian: binary-has-unneeded-section). The build ID stays.
foreach(_prog IN LISTS _sare_man_programs)
  install(CODE "if(CMAKE_INSTALL_DO_STRIP)
  execute_process(COMMAND \"${CMAKE_STRIP}\" --remove-section=.comment --remove-section=.note
                          \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/${_prog}\"
                  COMMAND_ERROR_IS_FATAL ANY)
endif()")
endforeach()

# Desktop integration, for the GUI only.
if(TARGET sare-studio)
  set(_sare_svg "${PROJECT_SOURCE_DIR}/resources/icons/sare-studio.svg")
  set(_sare_icons "${CMAKE_INSTALL_DATAROOTDIR}/icons/hicolor")
  install(FILES "${_sare_svg}" DESTINATION "${_sare_icons}/scalable/apps")
  find_program(SARE_RSVG_CONVERT rsvg-convert)
  if(SARE_RSVG_CONVERT)
    foreach(_size 16 22 24 32 48 64 128 256)
      set(_png "${_sare_gen_dir}/icons/${_size}x${_size}/sare-studio.png")
      add_custom_command(OUTPUT "${_png}"
                         COMMAND "${CMAKE_COMMAND}" -E make_directory "${_sare_gen_dir}/icons/${_size}x${_size}"
                         COMMAND "${SARE_RSVG_CONVERT}" --width=${_size} --height=${_size} --format=png
                                 "--output=${_png}" "${_sare_svg}"
                         DEPENDS "${_sare_svg}"
                         COMMENT "Rendering the ${_size}x${_size} icon" VERBATIM)
      list(APPEND _sare_generated "${_png}")
      install(FILES "${_png}" DESTINATION "${_sare_icons}/${_size}x${_size}/apps")
    endforeach()
  else()
    message(WARNING "rsvg-convert not found: only the SVG icon is installed (librsvg2-bin)")
  endif()
  install(FILES "${_sare_pkg_dir}/sare-studio.desktop" DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/applications")
  install(FILES "${_sare_pkg_dir}/org.sare.Studio.metainfo.xml" DESTINATION "${CMAKE_INSTALL_DATAROOTDIR}/metainfo")
endif()

# CAN on a real workstation: can0 up at 1 Mbit/s whenever systemd-networkd sees it.
# Always /usr/lib, as systemd-networkd reads it (the same directory as /lib on a
# merged-/usr Debian 12). The vcan files are examples to copy, not active config.
install(FILES "${_sare_pkg_dir}/can/80-sare-can0.network" DESTINATION "lib/systemd/network")
install(FILES "${_sare_pkg_dir}/can/vcan0.netdev" "${_sare_pkg_dir}/can/vcan0.network"
        DESTINATION "${_sare_doc_dir}/examples")

add_custom_target(sare_package_files ALL DEPENDS ${_sare_generated})
