find_package(GTest REQUIRED)
include(GoogleTest)

# CPU tests: no GL context (the engine's scene logic is testable without one).
add_executable(teardrop_unit_tests
  unit/CameraTest.cpp
  unit/CityGeneratorTest.cpp
  unit/FontAtlasTest.cpp
  unit/FontValidationTest.cpp
  unit/FPSControllerTest.cpp
  unit/FuzzRegressionTest.cpp
  unit/InputTest.cpp
  unit/JsonReaderTest.cpp
  unit/DdsTest.cpp
  unit/ErrorIdTest.cpp
  unit/GBufferEncodingTest.cpp
  unit/GltfLoaderTest.cpp
  unit/GltfSceneTest.cpp
  unit/GltfAnimationTest.cpp
  unit/NodeAnimationTest.cpp
  unit/DrawListTest.cpp
  unit/FrameLightsTest.cpp
  unit/ImageTest.cpp
  unit/InputLimitsTest.cpp
  unit/MaterialTest.cpp
  unit/MeshCacheTest.cpp
  unit/ObjCorpusTest.cpp
  unit/ObjLoaderTest.cpp
  unit/PlatformOptionsTest.cpp
  unit/RenderGraphTest.cpp
  unit/FrameGraphTest.cpp
  unit/OutputTransformTest.cpp
  unit/RenderOptionTableTest.cpp
  unit/SceneFileTest.cpp
  unit/SceneTest.cpp
  unit/ShaderSourceTest.cpp
  unit/ShadowCascadesTest.cpp
  unit/SupportTest.cpp
  unit/TransformTest.cpp
  unit/UntrustedInputTest.cpp
)
target_link_libraries(teardrop_unit_tests PRIVATE teardrop_engine teardrop_citygen GTest::gtest_main)
target_compile_definitions(teardrop_unit_tests PRIVATE
  TEARDROP_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TEARDROP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# The AO values files of the ray-traced reference (bench/reference): CPU only, where Embree is.
if(TARGET teardrop_ao_reference)
  target_sources(teardrop_unit_tests PRIVATE unit/AoValuesFileTest.cpp)
  target_link_libraries(teardrop_unit_tests PRIVATE teardrop_ao_reference)
endif()
gtest_discover_tests(teardrop_unit_tests DISCOVERY_TIMEOUT 60)

# GL tests: headless EGL contexts, run once per API (the GLES run proves the web shaders).
add_executable(teardrop_gl_tests
  gl/GlTestSupport.cpp
  gl/DeferredTest.cpp
  gl/DepthTest.cpp
  gl/GltfTextureTest.cpp
  gl/NumericHardCasesTest.cpp
  gl/FrameWorkTest.cpp
  gl/OcclusionTest.cpp
  gl/GoldenTest.cpp
  gl/OutputTest.cpp
  gl/GuiTextTest.cpp
  gl/CityTest.cpp
  gl/MaterialsTest.cpp
  gl/OversizedTextureTest.cpp
  gl/PackedMeshTest.cpp
  gl/PbrTest.cpp
  gl/RenderHardCasesTest.cpp
  gl/SsaoTest.cpp
  gl/ShadowTest.cpp
  gl/TextureFilteringTest.cpp
)
target_link_libraries(teardrop_gl_tests PRIVATE teardrop_engine teardrop_citygen GTest::gtest_main)
target_compile_definitions(teardrop_gl_tests PRIVATE
  TEARDROP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/goldens"
  TEARDROP_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes"
  TEARDROP_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TEARDROP_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
# The sanitizer build (TEARDROP_SANITIZE) runs the unit tests and the GLES context only: the
# engine code under test is the same in every context, and the other runs double its time.
if(TEARDROP_SANITIZE)
  set(TEARDROP_TEST_APIS gles)
  # Mesa's driver stays loaded in the sanitizer build: gl/KeepDriverLoaded.cpp says why.
  find_path(TEARDROP_DRI_DIR swrast_dri.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib64/dri /usr/lib/dri)
  if(TEARDROP_DRI_DIR)
    target_sources(teardrop_gl_tests PRIVATE gl/KeepDriverLoaded.cpp)
    target_compile_definitions(teardrop_gl_tests PRIVATE TEARDROP_DRI_DIR="${TEARDROP_DRI_DIR}")
    target_link_libraries(teardrop_gl_tests PRIVATE ${CMAKE_DL_LIBS})
  else()
    message(WARNING "swrast_dri.so not found: LeakSanitizer will report Mesa's driver allocations")
  endif()
else()
  set(TEARDROP_TEST_APIS gl gles)
endif()
foreach(api ${TEARDROP_TEST_APIS})
  gtest_discover_tests(teardrop_gl_tests TEST_PREFIX "${api}."
                       PROPERTIES ENVIRONMENT "TEARDROP_API=${api}" LABELS "${api}"
                       DISCOVERY_TIMEOUT 60)
endforeach()
# SSAO against the ray-traced reference (Embree, bench/reference): built where Embree is
# installed, which ./teardrop does (libembree-dev), so CI runs it.
if(TARGET teardrop_ao_reference)
  target_sources(teardrop_gl_tests PRIVATE gl/AoReferenceTest.cpp)
  target_link_libraries(teardrop_gl_tests PRIVATE teardrop_ao_reference)
else()
  message(WARNING "Embree missing: the AO reference test is not built (apt-get install libembree-dev)")
endif()

if(TEARDROP_SANITIZE)
  return()  # the rest are other contexts and whole programs, not more engine code
endif()

# The fallback paths, forced as on devices without the extensions. Two properties, not one
# ENVIRONMENT list: gtest_discover_tests splits a list at its semicolons and drops all but the
# first variable, which left these runs with every extension on.
#   gles-nofloat: float colour targets off (RGBA16F positions);
#   gles-fallbacks: float and half-float targets (RGBA32UI position bits), timer queries (CPU
#   pass times), S3TC (DDS decoded on the CPU) and clip control (standard depth) all off.
gtest_discover_tests(teardrop_gl_tests TEST_PREFIX "gles-nofloat."
                     PROPERTIES ENVIRONMENT "TEARDROP_API=gles"
                     ENVIRONMENT_MODIFICATION "TEARDROP_DISABLE_EXTENSIONS=set:EXT_color_buffer_float"
                     LABELS "fallback" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(teardrop_gl_tests TEST_PREFIX "gles-fallbacks."
                     PROPERTIES ENVIRONMENT "TEARDROP_API=gles"
                     ENVIRONMENT_MODIFICATION "TEARDROP_DISABLE_EXTENSIONS=set:EXT_color_buffer_float,EXT_color_buffer_half_float,EXT_disjoint_timer_query,EXT_texture_compression_s3tc,EXT_texture_compression_s3tc_srgb,EXT_clip_control"
                     LABELS "fallback" DISCOVERY_TIMEOUT 60)

# The command-line renderer end to end (PNG vs golden, statistics JSON, bad input).
foreach(api gl gles)
  add_test(NAME cli.render.${api}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_cli_test.sh $<TARGET_FILE:teardrop> ${api}
                   ${CMAKE_CURRENT_SOURCE_DIR}/goldens ${CMAKE_CURRENT_SOURCE_DIR}/data
                   ${CMAKE_BINARY_DIR}/test-output/cli)
  set_tests_properties(cli.render.${api} PROPERTIES LABELS "cli;${api}")
endforeach()

# glTF files made by tools written elsewhere (tools/gltf-corpus: obj2gltf, gltf-transform, each
# checked by gltf-validator), generated once per run from the OBJ corpus, render like their OBJ.
find_program(TEARDROP_NODE node)
if(TEARDROP_NODE)
  add_test(NAME gltf.corpus COMMAND ${CMAKE_SOURCE_DIR}/tools/gltf-corpus/make.sh ${CMAKE_BINARY_DIR}/gltf-corpus)
  set_tests_properties(gltf.corpus PROPERTIES FIXTURES_SETUP gltf_corpus LABELS "cli")
  foreach(api gl gles)
    add_test(NAME cli.gltf-corpus.${api}
             COMMAND ${TEARDROP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/gltf_corpus_test.mjs $<TARGET_FILE:teardrop> ${api}
                     ${CMAKE_BINARY_DIR}/gltf-corpus ${CMAKE_BINARY_DIR}/test-output/gltf-corpus-${api})
    set_tests_properties(cli.gltf-corpus.${api} PROPERTIES FIXTURES_REQUIRED gltf_corpus LABELS "cli;${api}")
  endforeach()
else()
  add_test(NAME gltf.corpus COMMAND ${CMAKE_COMMAND} -E false)
  set_tests_properties(gltf.corpus PROPERTIES LABELS "cli")
  message(WARNING "node not found: the glTF corpus test (gltf.corpus) fails until it is installed")
endif()

# The repository stands alone: nothing tracked points at ../shared (the data's origin).
add_test(NAME repo.standalone COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/standalone_test.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(repo.standalone PROPERTIES LABELS "cli")

# The generated regions of README.md and docs/ (tables, readings) are what their benchmark data
# renders: nobody edits a figure by hand (tools/docs/README.md).
find_program(TEARDROP_PYTHON3 python3)
if(TEARDROP_PYTHON3)
  add_test(NAME docs.generated COMMAND ${TEARDROP_PYTHON3} ${CMAKE_SOURCE_DIR}/tools/docs/generated.py
           --root ${CMAKE_SOURCE_DIR} --check)
else()
  add_test(NAME docs.generated COMMAND ${CMAKE_COMMAND} -E echo "docs.generated needs python3, which was not found")
  set_tests_properties(docs.generated PROPERTIES WILL_FAIL TRUE)
endif()
add_test(NAME docs.generated_test COMMAND ${TEARDROP_PYTHON3} -m unittest -q test_generated
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tools/docs)
set_tests_properties(docs.generated docs.generated_test PROPERTIES LABELS "cli")

# The example app runs headless through TEARDROP_MAIN on both APIs.
foreach(api gl gles)
  add_test(NAME example.hello.${api} COMMAND teardrop-hello --headless --frames 3 --api ${api})
  set_tests_properties(example.hello.${api} PROPERTIES LABELS "example;${api}")
endforeach()

# The native window on a virtual X display (xvfb-run; ./teardrop installs xvfb).
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  foreach(api gl gles)
    add_test(NAME cli.view.${api}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/view_xvfb_test.sh $<TARGET_FILE:teardrop> ${api}
                     ${CMAKE_BINARY_DIR}/test-output/cli)
    set_tests_properties(cli.view.${api} PROPERTIES LABELS "cli;${api}")
  endforeach()
else()
  message(WARNING "xvfb-run missing: the native window test is not registered (apt-get install xvfb xauth)")
endif()
