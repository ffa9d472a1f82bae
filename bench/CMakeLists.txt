add_executable(teardrop-bench frame_bench.cpp)
target_link_libraries(teardrop-bench PRIVATE teardrop_engine)
set_target_properties(teardrop-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
