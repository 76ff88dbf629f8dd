# `cmake --install` and `cpack -G DEB` (docs/install.md). What an installed specula needs at run
# time: the executable, the committed scenes (self-contained .gltf files; the default scene is
# found at <bindir>/../share/specula/scenes, app/cli_common.cpp), the font of the overlay and
# the charts from Debian's fonts-dejavu-core (SPECULA_FONT_PATH, a dependency, not copied). The
# shaders are embedded in the binary (cmake/SpeculaShaders.cmake); OpenImageIO's module goes to
# <libdir>/specula (cmake/SpeculaImageModule.cmake). Tests, the scene generator and the static
# libraries are not installed.
# Debian's doc folder is named after the package: share/doc/specula, not GNUInstallDirs'
# share/doc/Specula (an explicit -DCMAKE_INSTALL_DOCDIR= is kept).
if(CMAKE_INSTALL_DOCDIR STREQUAL "${CMAKE_INSTALL_DATAROOTDIR}/doc/${PROJECT_NAME}")
  set(CMAKE_INSTALL_DOCDIR "${CMAKE_INSTALL_DATAROOTDIR}/doc/specula")
endif()
install(TARGETS specula RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenes/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/specula/scenes
  FILES_MATCHING PATTERN "*.gltf" PATTERN "*.glb" PATTERN "*.bin" PATTERN "*.png"
                 PATTERN "*.jpg" PATTERN "*.jpeg" PATTERN "*.ktx2" PATTERN "README.md")
foreach(doc README.md LICENSE LICENSE.md LICENSE.txt COPYING NOTICE)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${doc})
    install(FILES ${PROJECT_SOURCE_DIR}/${doc} DESTINATION ${CMAKE_INSTALL_DOCDIR})
  endif()
endforeach()
if(EXISTS ${PROJECT_SOURCE_DIR}/docs/install.md)
  install(FILES ${PROJECT_SOURCE_DIR}/docs/install.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

# The Debian package: `cd build && cpack -G DEB` writes specula_<version>_<arch>.deb.
set(CPACK_PACKAGE_NAME specula)
set(CPACK_PACKAGE_VENDOR "Specula")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "Specula developers <specula@example.org>"
  CACHE STRING "Maintainer of the Debian package")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "real-time recursive specular reflections and a ray tracer to measure them")
set(CPACK_PACKAGE_DESCRIPTION
  "Specula renders planar and curved mirrors with recursive reflections in real time after\
 Nielsen and Christensen (2002) on OpenGL 4.x (headless through EGL, or in a window), and\
 measures the images against an Embree ray tracer. The package holds the specula command\
 (render, view, info, reference, compare, bench, stability, soak) and its test scenes.")
set(CPACK_PACKAGE_INSTALL_DIRECTORY specula)
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_STRIP_FILES ON)
# Libraries the binary links against: found by dpkg-shlibdeps (dpkg-dev, part of
# build-essential) when it is there, else the Debian 12 packages of scripts/install-deps.sh's
# -dev packages. Always: what is not linked but loaded at run time. libepoxy opens libEGL.so.1
# (libegl1) with dlopen; a GL driver must provide EGL (Mesa here, or a vendor's); the overlay
# reads DejaVu Sans from fonts-dejavu-core.
set(SPECULA_DEB_RUNTIME_DEPENDS "libegl1, fonts-dejavu-core")
find_program(SPECULA_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(SPECULA_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${SPECULA_DEB_RUNTIME_DEPENDS}")
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6, libstdc++6, libgcc-s1, libglfw3, libepoxy0,\
 libopenimageio2.4, libembree3-3, libtbb12, libmeshoptimizer2d, libtinygltf2d, libstb0,\
 ${SPECULA_DEB_RUNTIME_DEPENDS}")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl-mesa0, libgl1-mesa-dri")
include(CPack)
