# The specula executable: main.cpp dispatches sub-commands; CLI parsing and GLFW live here.
file(GLOB SPECULA_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(specula ${SPECULA_APP_SOURCES})
target_link_libraries(specula PRIVATE specula_core specula_ui specula_warnings CLI11::CLI11 glfw
  PkgConfig::EPOXY nlohmann_json::nlohmann_json)
specula_keep_modules_loaded(specula)
