# SPDX-License-Identifier: MIT
# cpack -G DEB from the build folder into a temporary folder, then: the
# files of both packages (dpkg -c), their Depends (dpkg-deb -f), and both
# unpacked (dpkg-deb -x) into a temporary root: its dactyl runs from another
# folder and finds its data under the root's /usr/share/dactyl, and a
# program outside Dactyl's tree builds against the root's CMake package.
# Run by ctest: -DBUILD=<build> -DSOURCE=<source> -DVERSION=<version>.
include(${CMAKE_CURRENT_LIST_DIR}/support/installed_dactyl.cmake)

dactyl_temp_dir(temp)
run_checked(out IN "${BUILD}" cpack -G DEB --config "${BUILD}/CPackConfig.cmake"
            -B "${temp}/out")
file(GLOB programs_deb "${temp}/out/dactyl_${VERSION}_*.deb")
file(GLOB dev_deb "${temp}/out/libdactyl-dev_${VERSION}_*.deb")
if(NOT programs_deb OR NOT dev_deb)
  file(GLOB made "${temp}/out/*.deb")
  fail("cpack made '${made}', expected dactyl_${VERSION}_ARCH.deb and libdactyl-dev_${VERSION}_ARCH.deb:\n${out}")
endif()

# dpkg -c lines end with the path: "-rwxr-xr-x root/root 123 2024-01-01 00:00 ./usr/bin/dactyl".
# LIB/ stands for lib/ or lib/<multiarch>/ (GNUInstallDirs' choice).
function(expect_listed deb)
  run_checked(listing dpkg -c "${deb}")
  foreach(path IN LISTS ARGN)
    string(REPLACE "." "\\." pattern "${path}")
    string(REPLACE "LIB/" "lib/([^/]+/)?" pattern "${pattern}")
    string(REGEX MATCH " \\./usr/${pattern}(\n|$)" found "${listing}")
    if(NOT found)
      fail("${deb} lacks /usr/${path}:\n${listing}")
    endif()
  endforeach()
endfunction()
expect_listed("${programs_deb}" bin/dactyl bin/dactyl-play bin/dactyl-editor
  share/dactyl/alphabets/international/alphabet.json share/dactyl/alphabets/international/A.xml
  share/dactyl/alphabets/international/release.xml share/dactyl/alphabets/gesture.dtd
  share/dactyl/assets/hand/hand.json share/dactyl/assets/hand/skin.glb)
expect_listed("${dev_deb}" include/dactyl/motion/speller.h include/dactyl/gl/camera.h
  include/dactyl/collision/collision.h LIB/libdactyl_core.a LIB/libdactyl_gl.a
  LIB/libdactyl_collision.a LIB/cmake/Dactyl/DactylConfig.cmake
  LIB/cmake/Dactyl/DactylConfigVersion.cmake LIB/cmake/Dactyl/DactylTargets.cmake)

# The programs' Depends from dpkg-shlibdeps (their shared libraries) and the
# font by hand; the development package's the -dev packages it links.
run_checked(depends dpkg-deb -f "${programs_deb}" Depends)
foreach(package libc6 libstdc\\+\\+6 libtinyxml2-9 libutf8proc2 libtinyobjloader libglfw3
    libgtk-3-0 libepoxy0 libgif7 libavcodec59 libavformat59 libswscale6 fonts-dejavu-core)
  if(NOT depends MATCHES "(^|, )${package}[^,]*(,|\n|$)")
    fail("dactyl's Depends lacks ${package}: ${depends}")
  endif()
endforeach()
run_checked(dev_depends dpkg-deb -f "${dev_deb}" Depends)
expect_contains("${dev_depends}" "dactyl (= ${VERSION}), pkg-config, libtinyxml2-dev"
                "libdactyl-dev's Depends")

# Unpacked into a root, as dpkg would install them under /.
foreach(deb "${programs_deb}" "${dev_deb}")
  run_checked(out dpkg-deb -x "${deb}" "${temp}/root")
endforeach()
# Each program starts (its shared libraries resolve) and prints its usage.
foreach(program dactyl dactyl-play dactyl-editor)
  run_checked(help "${temp}/root/usr/bin/${program}" --help)
  expect_contains("${help}" "Usage: ${program}" "${program} --help")
endforeach()
run_checked(version "${temp}/root/usr/bin/dactyl" --version)
expect_contains("${version}" "dactyl ${VERSION}\n" "dactyl --version against the package's version")
check_installed_dactyl("${temp}/root/usr/bin" "${temp}/root/usr/bin/../share/dactyl"
                       "${temp}/elsewhere")
check_consumer("${SOURCE}" "${temp}/root/usr" "${temp}/root/usr/bin" "${temp}/consumer")

file(SIZE "${programs_deb}" programs_size)
file(SIZE "${dev_deb}" dev_size)
message(STATUS "${programs_deb}: ${programs_size} bytes, Depends: ${depends}")
message(STATUS "${dev_deb}: ${dev_size} bytes")
file(REMOVE_RECURSE "${temp}")
message(STATUS "the Debian packages work")
