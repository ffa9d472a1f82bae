cmake_minimum_required(VERSION 3.20)
project(Teardrop VERSION 0.1.0 LANGUAGES CXX)

# One engine core, two targets: native (EGL headless + GLFW window, GL 4.2 core or GLES 3.0)
# and web (Emscripten -> WASM + WebGL2). Which one is decided by the toolchain, never by engine/.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(TEARDROP_WEB ${EMSCRIPTEN})
option(TEARDROP_BUILD_TESTS "Build the GoogleTest suites (native only)" ON)

include(cmake/StageDependencies.cmake)

# The libFuzzer build (clang, sanitizers) holds only the fuzz targets.
option(TEARDROP_FUZZ "Build only the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(TEARDROP_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

if(MSVC)
else()
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
endif()

add_subdirectory(platform)
add_subdirectory(engine)
if(TEARDROP_WEB)
  add_subdirectory(web)
else()
  add_subdirectory(native)
  add_subdirectory(bench)
  if(TEARDROP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()
