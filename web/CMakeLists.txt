# The web target: engine core -> WASM + WebGL2, shaders embedded in the module's file system.
add_executable(teardrop_web main.cpp WebState.cpp)
target_link_libraries(teardrop_web PRIVATE teardrop_engine)
# teardrop-core.js: an ES module whose default export makes one engine instance (one per
# viewer: web/teardrop.js is the public API over it).
set_target_properties(teardrop_web PROPERTIES OUTPUT_NAME teardrop-core SUFFIX ".js"
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/site)
target_link_options(teardrop_web PRIVATE
  -sALLOW_MEMORY_GROWTH=1
  # teardrop.js knows these two (kInitialMemory, kMaxMemory): with IMPORTED_MEMORY it makes
  # the memory itself when a page gives a viewer a smaller maximum (the maxMemory option).
  -sINITIAL_MEMORY=16MB
  -sMAXIMUM_MEMORY=4GB
  -sIMPORTED_MEMORY=1
  # Memory that cannot grow aborts with Emscripten's "Cannot enlarge memory arrays ... (OOM)"
  # (teardrop.js names the file and starts a fresh instance). Without it operator new's
  # std::bad_alloc escapes as a bare number (exception catching is off), skipping every
  # destructor on the way, and the page saw only that number.
  -sABORTING_MALLOC=1
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createTeardropCore
  -sEXPORTED_FUNCTIONS=_main,_malloc,_free
  -sEXPORTED_RUNTIME_METHODS=UTF8ToString,HEAPU8,FS,GL
  -sENVIRONMENT=web
  # SHELL: keeps CMake from merging the repeated --embed-file flags.
  "SHELL:--embed-file ${CMAKE_SOURCE_DIR}/shaders_es@/shaders_es"
  "SHELL:--embed-file ${TEARDROP_DEFAULT_FONT}@${TEARDROP_DEFAULT_FONT}")
# Relink when a shader changes: they are inside the module.
file(GLOB TEARDROP_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders_es/*)
set_property(TARGET teardrop_web APPEND PROPERTY LINK_DEPENDS ${TEARDROP_SHADER_FILES})
# The pages and the public module ship beside the core (Emscripten's own HTML is not used);
# copied whenever they change, without relinking the core.
set(TEARDROP_SITE_FILES index.html embed.html viewer.html teardrop.js demo.js demo.css)
set(TEARDROP_SITE_OUTPUTS)
foreach(file ${TEARDROP_SITE_FILES})
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/site/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${CMAKE_BINARY_DIR}/site/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  list(APPEND TEARDROP_SITE_OUTPUTS ${CMAKE_BINARY_DIR}/site/${file})
endforeach()
add_custom_target(teardrop_site ALL DEPENDS ${TEARDROP_SITE_OUTPUTS})
