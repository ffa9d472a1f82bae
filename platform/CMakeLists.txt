# platform/: the only code that knows GL 4.2 core from GLES 3.0 / WebGL2.
add_library(teardrop_platform STATIC
  Api.cpp Capabilities.cpp ClipControl.cpp Context.cpp ContextOptions.cpp GlfwContext.cpp ShaderSource.cpp
  TextureFormat.cpp)
target_include_directories(teardrop_platform PUBLIC ${CMAKE_SOURCE_DIR})
# Staged third-party headers are SYSTEM: their warnings are not ours to fix.
target_include_directories(teardrop_platform SYSTEM PUBLIC ${TEARDROP_DEPS_INCLUDE})

if(TEARDROP_WEB)
  target_sources(teardrop_platform PRIVATE ContextFactoryWeb.cpp MainLoopWeb.cpp)
  target_compile_definitions(teardrop_platform PRIVATE TEARDROP_SHADER_DIR="/shaders_es")
  target_link_options(teardrop_platform PUBLIC -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2
                      -sMAX_WEBGL_VERSION=2)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
  target_sources(teardrop_platform PRIVATE ContextFactoryNative.cpp EglContext.cpp
                 OffscreenOutput.cpp MainLoopNative.cpp)
  target_compile_definitions(teardrop_platform PRIVATE
    TEARDROP_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders_es")
  # glvnd: libOpenGL dispatches GL calls to the current context (desktop or ES); libEGL makes it.
  target_link_libraries(teardrop_platform PUBLIC OpenGL EGL PkgConfig::GLFW3)
endif()
