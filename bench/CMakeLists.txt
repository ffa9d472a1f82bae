add_executable(teardrop-bench frame_bench.cpp)
target_link_libraries(teardrop-bench PRIVATE teardrop_engine)
set_target_properties(teardrop-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Asset-loading benchmark (issue 5): OBJ, mesh cache and read floor, docs/asset-loading.md.
add_executable(teardrop-asset-bench asset_bench.cpp)
target_link_libraries(teardrop-asset-bench PRIVATE teardrop_engine)
set_target_properties(teardrop-asset-bench PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Occlusion culling's cost and error on a walk down the city's street, docs/occlusion.md.
add_executable(teardrop-occlusion-bench occlusion_walk.cpp)
target_link_libraries(teardrop-occlusion-bench PRIVATE teardrop_engine)
set_target_properties(teardrop-occlusion-bench PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
