# Header-only dependencies (GLM, tinyobjloader, stb) are staged from the system's packages into
# an include folder in the build tree. Emscripten must never see /usr/include (its own libc and
# GL headers would clash with the host's), so both builds use this one staged folder.
set(TEARDROP_DEPS_INCLUDE ${CMAKE_BINARY_DIR}/deps-include)
set(TEARDROP_SYSTEM_INCLUDE "/usr/include" CACHE PATH "Where the host's dependency headers live")

function(teardrop_stage_dir name)
  if(NOT EXISTS ${TEARDROP_SYSTEM_INCLUDE}/${name})
    message(FATAL_ERROR "Missing dependency headers ${TEARDROP_SYSTEM_INCLUDE}/${name} "
                        "(run ./teardrop setup, which installs them)")
  endif()
  file(COPY ${TEARDROP_SYSTEM_INCLUDE}/${name} DESTINATION ${TEARDROP_DEPS_INCLUDE})
endfunction()

function(teardrop_stage_file src dst)
  if(NOT EXISTS ${src})
    message(FATAL_ERROR "Missing dependency header ${src} (run ./teardrop setup, which installs it)")
  endif()
  configure_file(${src} ${TEARDROP_DEPS_INCLUDE}/${dst} COPYONLY)
endfunction()

teardrop_stage_dir(glm)
teardrop_stage_file(${TEARDROP_SYSTEM_INCLUDE}/tiny_obj_loader.h tiny_obj_loader.h)
# tinygltf parses its JSON with nlohmann/json, which it includes as <nlohmann/json.hpp>.
teardrop_stage_file(${TEARDROP_SYSTEM_INCLUDE}/tiny_gltf.h tiny_gltf.h)
teardrop_stage_dir(nlohmann)
# stb_image from third_party/stb (upstream 2.30; its NOTICE says why not the system's 2.27).
teardrop_stage_file(${CMAKE_SOURCE_DIR}/third_party/stb/stb_image.h stb/stb_image.h)
teardrop_stage_file(${TEARDROP_SYSTEM_INCLUDE}/stb/stb_image_write.h stb/stb_image_write.h)
teardrop_stage_file(${TEARDROP_SYSTEM_INCLUDE}/stb/stb_truetype.h stb/stb_truetype.h)
