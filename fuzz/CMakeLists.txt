# libFuzzer targets with AddressSanitizer + UBSan (clang only; configured by ./teardrop fuzz
# into build/fuzz). They build the CPU-only asset code straight from engine/ with the
# sanitizers on, without GL, so a finding is about parsing, never about a driver.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)
set(ENGINE ${CMAKE_SOURCE_DIR}/engine)
add_library(teardrop_fuzz_assets STATIC
  ${ENGINE}/assets/MeshCache.cpp
  ${ENGINE}/assets/MeshChunking.cpp
  ${ENGINE}/assets/ObjLoadReport.cpp
  ${ENGINE}/assets/ObjLoader.cpp
  ${ENGINE}/assets/PackedMesh.cpp
  ${ENGINE}/assets/Tangents.cpp
  ${ENGINE}/assets/TinyObjImplementation.cpp
  ${ENGINE}/core/AtomicFile.cpp
  ${ENGINE}/core/Checksum.cpp
  ${ENGINE}/core/Json.cpp
  ${ENGINE}/core/LargeAllocator.cpp
  ${ENGINE}/core/MappedFile.cpp
  ${ENGINE}/core/Progress.cpp
)
target_include_directories(teardrop_fuzz_assets PUBLIC ${ENGINE} ${CMAKE_SOURCE_DIR})
target_include_directories(teardrop_fuzz_assets SYSTEM PUBLIC ${TEARDROP_DEPS_INCLUDE})
target_compile_options(teardrop_fuzz_assets PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(teardrop_fuzz_assets PUBLIC ${SANITIZE})

foreach(name obj_fuzzer cache_fuzzer)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE teardrop_fuzz_assets)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
