# One interface target that carries Specula's warning flags and sanitizer options; every
# first-party target links it. Third-party headers are SYSTEM includes, so their warnings stay theirs.
add_library(specula_warnings INTERFACE)
target_compile_options(specula_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 at -O3 reports -Wrestrict on ordinary std::string concatenation inside libstdc++
# (GCC bug 105329, a false positive); keep the warning off there so Release builds with -Werror.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(specula_warnings INTERFACE -Wno-restrict)
endif()
if(SPECULA_WERROR)
  target_compile_options(specula_warnings INTERFACE -Werror)
endif()
if(SPECULA_SANITIZE)
  target_compile_options(specula_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(specula_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Executables that create GL contexts: in sanitizer builds, dlclose() keeps modules mapped so
# that LeakSanitizer can see the GL driver's memory still referenced from its globals at exit
# (the reason is in tests/sanitizers/keep_modules_loaded.cpp). Nothing in other builds.
function(specula_keep_modules_loaded target)
  if(SPECULA_SANITIZE)
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizers/keep_modules_loaded.cpp)
    target_link_options(${target} PRIVATE -Wl,--export-dynamic-symbol=dlclose)
  endif()
endfunction()
