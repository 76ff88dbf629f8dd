# The specula executable: main.cpp dispatches sub-commands; CLI parsing and GLFW live here.
# The options shared by the sub-commands (cli_common.cpp) are a library of their own, so that the
# unit tests check them in-process.
file(GLOB SPECULA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SPECULA_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli_common.cpp)
add_library(specula_cli STATIC cli_common.cpp)
target_link_libraries(specula_cli PUBLIC specula_core CLI11::CLI11 PRIVATE specula_warnings)
add_executable(specula ${SPECULA_APP_SOURCES})
# One compiler run per batch of sub-command files: each file includes CLI11 (header-only; its
# validators are objects built in every file that includes it), which alone took 12 s a file
# under ASan.
set_target_properties(specula PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
target_link_libraries(specula PRIVATE specula_cli specula_core specula_ui specula_warnings
  CLI11::CLI11 glfw PkgConfig::EPOXY nlohmann_json::nlohmann_json)
specula_keep_modules_loaded(specula)
specula_use_image_module(specula)
# The top: app/ may include every layer of core/ and the overlay, never the tests.
specula_check_includes(specula DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} ALLOWED app core ui)
# Where an installed specula finds its default scene, relative to its own folder (as installed:
# ${CMAKE_INSTALL_BINDIR} -> ${CMAKE_INSTALL_DATADIR}/specula/scenes, see cmake/SpeculaInstall.cmake).
if(IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}")
  set(SPECULA_INSTALLED_SCENES "${CMAKE_INSTALL_FULL_DATADIR}/specula/scenes")
else()
  file(RELATIVE_PATH SPECULA_INSTALLED_SCENES "/prefix/${CMAKE_INSTALL_BINDIR}"
    "/prefix/${CMAKE_INSTALL_DATADIR}/specula/scenes")
endif()
target_compile_definitions(specula_cli PRIVATE SPECULA_INSTALLED_SCENES="${SPECULA_INSTALLED_SCENES}")
