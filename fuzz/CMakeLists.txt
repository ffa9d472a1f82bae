# libFuzzer targets with AddressSanitizer + UBSan (clang only; configured by ./teardrop fuzz
# into build/fuzz). The whole engine is compiled here with the sanitizers and coverage on (no
# GL call is ever made: the targets reach only parsing and CPU-side asset code), so a finding
# is about reading input, never about a driver. One engine source list (engine/CMakeLists.txt)
# serves this build and the others.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
set(IGNORE ${CMAKE_CURRENT_SOURCE_DIR}/instrumentation-ignore.txt)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link -fsanitize-ignorelist=${IGNORE}
                    -fsanitize-coverage-ignorelist=${IGNORE})
add_link_options(${SANITIZE})
add_subdirectory(${CMAKE_SOURCE_DIR}/platform ${CMAKE_BINARY_DIR}/platform)
add_subdirectory(${CMAKE_SOURCE_DIR}/engine ${CMAKE_BINARY_DIR}/engine)

# fuzz/targets.txt is the one list of targets: each NAME there is NAME_fuzzer.cpp here, with
# its seeds in corpus/NAME/ (and dict/NAME.dict where the format has keywords).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt FUZZ_TARGETS REGEX "^[a-z0-9]+$")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.txt)
foreach(name ${FUZZ_TARGETS})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE teardrop_engine)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the committed seed corpora (fuzz/corpus/) with the engine's own writers.
add_executable(fuzz_seeds make_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE teardrop_engine)
target_compile_definitions(fuzz_seeds PRIVATE
  TEARDROP_TESTDATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
