# SPDX-License-Identifier: MIT
# Installing Dactyl as a library: dactyl_core, dactyl_collision and dactyl_gl
# (the libraries with public headers; dactyl_app and the editor's core are
# the programs' own), their headers and the CMake package that
# find_package(Dactyl) reads, with the imported targets Dactyl::core,
# Dactyl::collision and Dactyl::gl. Then CPack's two Debian packages:
# dactyl (the programs and the data) and libdactyl-dev (the rest).
# docs/packaging.md describes the installed tree.
include(CMakePackageConfigHelpers)

set(DACTYL_CMAKE_PACKAGE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Dactyl")

install(TARGETS dactyl_core dactyl_collision dactyl_gl EXPORT DactylTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
# Only the public headers: runtime/src and the libraries' src/ stay private.
install(DIRECTORY
    ${PROJECT_SOURCE_DIR}/runtime/include/
    ${PROJECT_SOURCE_DIR}/runtime/collision/include/
    ${PROJECT_SOURCE_DIR}/runtime/gl/include/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
  FILES_MATCHING PATTERN "*.h")
install(EXPORT DactylTargets NAMESPACE Dactyl::
  DESTINATION ${DACTYL_CMAKE_PACKAGE_DIR} COMPONENT development)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/DactylConfig.cmake.in
  ${PROJECT_BINARY_DIR}/DactylConfig.cmake
  INSTALL_DESTINATION ${DACTYL_CMAKE_PACKAGE_DIR}
  PATH_VARS DACTYL_INSTALL_DATA_DIR)
# Before 1.0 a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/DactylConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/DactylConfig.cmake
  ${PROJECT_BINARY_DIR}/DactylConfigVersion.cmake
  DESTINATION ${DACTYL_CMAKE_PACKAGE_DIR} COMPONENT development)

# cpack -G DEB (or the `package` target) in the build folder.
#
# The programs' Depends come from dpkg-shlibdeps (dpkg-dev), which reads the
# shared libraries the installed binaries link and names the Debian packages
# and versions that provide them: exact for whatever the build linked, and
# never stale when a dependency changes. It cannot see what a program opens
# by name, so the DejaVu font (the letter strip and captions,
# runtime/gl/src/text_raster.cpp) is listed by hand, and Mesa's drivers for
# headless rendering are recommended. libdactyl-dev holds static libraries:
# nothing for dpkg-shlibdeps to read, so its Depends list the -dev packages
# whose libraries a program linking Dactyl::core and Dactyl::gl needs, the
# ones cmake/DactylConfig.cmake.in finds.
set(CPACK_PACKAGE_NAME dactyl)
set(CPACK_PACKAGE_VENDOR "Dactyl")
set(CPACK_PACKAGE_CONTACT "Dactyl maintainers <maintainers@users.noreply.dactyl.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Fingerspelling animated with a 3D hand")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL programs development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)

set(CPACK_DEBIAN_PROGRAMS_PACKAGE_NAME dactyl)
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_DEPENDS "fonts-dejavu-core")
set(CPACK_DEBIAN_PROGRAMS_PACKAGE_RECOMMENDS "libgl1-mesa-dri, libegl-mesa0")
# Debian's synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY; these follow it.
set(CPACK_COMPONENT_PROGRAMS_DESCRIPTION "The programs and the alphabets: \
dactyl (check, spell, render and export alphabets), dactyl-play (the player) \
and dactyl-editor (the gesture editor), with the bundled alphabets and the \
hand model under /usr/share/dactyl.")

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME libdactyl-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "dactyl (= ${PROJECT_VERSION}), pkg-config, libtinyxml2-dev, libtinyobjloader-dev, libutf8proc-dev, libglm-dev, libepoxy-dev, libstb-dev, libgif-dev, libavcodec-dev, libavformat-dev, libavutil-dev, libswscale-dev")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION "The libraries: dactyl_core \
(the hand model, gestures, timing, the speller, their files and exports), \
dactyl_collision and dactyl_gl (the renderer), static, with their headers and \
the CMake package: find_package(Dactyl) gives Dactyl::core, Dactyl::collision \
and Dactyl::gl.")
include(CPack)
