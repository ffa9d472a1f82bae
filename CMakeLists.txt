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

if(MSVC)
else()
  add_compile_options(-Wall -Wextra -Wno-unused-parameter)
endif()

# AddressSanitizer + UBSan over the engine, its test suites and the fuzz targets: one sanitized
# build (preset native-asan, clang) serves ./teardrop test (the unit tests and the GLES suite,
# tests/sanitizer/README.md) and ./teardrop fuzz (docs/fuzzing.md). Any undefined behaviour
# aborts the run that reached it; leaks are checked.
option(TEARDROP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TEARDROP_FUZZ "Also build the libFuzzer targets in fuzz/ (needs clang and TEARDROP_SANITIZE)" OFF)
if(TEARDROP_SANITIZE)
  set(TEARDROP_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${TEARDROP_SANITIZE_FLAGS})
  add_link_options(${TEARDROP_SANITIZE_FLAGS})
endif()
if(TEARDROP_FUZZ)
  if(NOT TEARDROP_SANITIZE OR NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "the fuzz targets need clang and TEARDROP_SANITIZE (preset native-asan)")
  endif()
  # Coverage for libFuzzer in every object; test programs link it too and never read it. The
  # ignore list leaves a few per-element loops uninstrumented (fuzz/instrumentation-ignore.txt).
  set(TEARDROP_FUZZ_IGNORE ${CMAKE_SOURCE_DIR}/fuzz/instrumentation-ignore.txt)
  add_compile_options(-fsanitize=fuzzer-no-link -fsanitize-ignorelist=${TEARDROP_FUZZ_IGNORE}
                      -fsanitize-coverage-ignorelist=${TEARDROP_FUZZ_IGNORE})
endif()

add_subdirectory(platform)
add_subdirectory(engine)
if(TEARDROP_WEB)
  add_subdirectory(web)
else()
  add_subdirectory(citygen)
  add_subdirectory(native)
  add_subdirectory(bench)
  if(TEARDROP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(TEARDROP_FUZZ)
    add_subdirectory(fuzz)
  endif()
endif()
