add_executable(teardrop main.cpp RenderOptions.cpp)
target_link_libraries(teardrop PRIVATE teardrop_engine)
set_target_properties(teardrop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
