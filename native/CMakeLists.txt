add_executable(teardrop main.cpp RenderOptions.cpp GenCityCommand.cpp ConvertCommand.cpp)
target_link_libraries(teardrop PRIVATE teardrop_engine teardrop_citygen)
set_target_properties(teardrop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The first scene of Teardrop's history (docs/history.md), written against the public API (see README).
add_executable(teardrop-hello examples/hello.cpp)
target_link_libraries(teardrop-hello PRIVATE teardrop_engine)
set_target_properties(teardrop-hello PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
