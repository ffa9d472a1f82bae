# libFuzzer targets, built in the sanitized build (preset native-asan: clang, ASan + UBSan,
# coverage; the top-level CMakeLists.txt sets the flags for every object). The targets link the
# same engine library the sanitized test suites use, and make no GL call: they reach only
# parsing and CPU-side asset code, so a finding is about reading input, never about a driver.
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
# The font seeds are the unit tests' small font (tests/unit/TinyTrueType.h) in its variants.
target_include_directories(fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
