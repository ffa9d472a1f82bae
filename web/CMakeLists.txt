# The web target: engine core -> WASM + WebGL2, shaders embedded in the module's file system.
add_executable(teardrop_web main.cpp)
target_link_libraries(teardrop_web PRIVATE teardrop_engine)
set_target_properties(teardrop_web PROPERTIES OUTPUT_NAME teardrop SUFFIX ".js"
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/site)
target_link_options(teardrop_web PRIVATE
  -sALLOW_MEMORY_GROWTH=1
  -sEXPORTED_RUNTIME_METHODS=UTF8ToString,HEAPU8,FS
  -sENVIRONMENT=web
  # SHELL: keeps CMake from merging the repeated --embed-file flags.
  "SHELL:--embed-file ${CMAKE_SOURCE_DIR}/shaders_es@/shaders_es"
  "SHELL:--embed-file ${TEARDROP_DEFAULT_FONT}@${TEARDROP_DEFAULT_FONT}")
# Relink when a shader changes: they are inside the module.
file(GLOB TEARDROP_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders_es/*)
set_property(TARGET teardrop_web APPEND PROPERTY LINK_DEPENDS ${TEARDROP_SHADER_FILES})
# The page ships beside the module (Emscripten's own HTML output is not used).
add_custom_command(TARGET teardrop_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/index.html
          ${CMAKE_BINARY_DIR}/site/index.html)
