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

# AddressSanitizer + UBSan over the engine and its test suites (preset native-asan, run by
# ./teardrop test in the GLES context). Any undefined behaviour aborts the test that reached it;
# leaks are checked with the suppressions in tests/sanitizer/ (Mesa and EGL only, each with its
# reason).
option(TEARDROP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TEARDROP_SANITIZE)
  set(TEARDROP_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${TEARDROP_SANITIZE_FLAGS})
  add_link_options(${TEARDROP_SANITIZE_FLAGS})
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
