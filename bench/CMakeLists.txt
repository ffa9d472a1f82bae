add_executable(teardrop-bench frame_bench.cpp)
target_link_libraries(teardrop-bench PRIVATE teardrop_engine)
set_target_properties(teardrop-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Asset-loading benchmark (issue 5): OBJ, mesh cache and read floor, docs/asset-loading.md.
add_executable(teardrop-asset-bench asset_bench.cpp)
target_link_libraries(teardrop-asset-bench PRIVATE teardrop_engine teardrop_citygen)
set_target_properties(teardrop-asset-bench PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Occlusion culling's cost and error on a walk down the city's street, docs/occlusion.md.
add_executable(teardrop-occlusion-bench occlusion_walk.cpp)
target_link_libraries(teardrop-occlusion-bench PRIVATE teardrop_engine)
set_target_properties(teardrop-occlusion-bench PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The ray-traced AO reference (Embree) that SSAO is judged against, docs/ao-reference.md.
find_package(embree 3 QUIET)
if(embree_FOUND)
  add_library(teardrop_ao_reference STATIC reference/AoReference.cpp reference/AoValuesFile.cpp
              reference/EmbreeScene.cpp reference/SunVisibility.cpp)
  target_link_libraries(teardrop_ao_reference PUBLIC teardrop_engine embree)
  target_include_directories(teardrop_ao_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  add_executable(teardrop-ao-reference ao_reference.cpp)
  target_link_libraries(teardrop-ao-reference PRIVATE teardrop_ao_reference)
  set_target_properties(teardrop-ao-reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
else()
  message(STATUS "Embree 3 not found (apt-get install libembree-dev): no AO reference")
endif()

# The measuring half of `teardrop report` (tools/report/report.py writes the page).
# Each section is one report/*Section.cpp that registers itself (report/ReportSection.h).
file(GLOB TEARDROP_REPORT_SECTIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*Section.cpp)
add_executable(teardrop-report-bench
  report/ReportMain.cpp
  report/ReportRender.cpp
  report/SectionJson.cpp
  report/ReportWorkloads.cpp
  ${TEARDROP_REPORT_SECTIONS}
)
target_link_libraries(teardrop-report-bench PRIVATE teardrop_engine teardrop_citygen)
target_include_directories(teardrop-report-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/report)
if(TARGET teardrop_ao_reference)  # the ray-traced AO reference, for the ao section
  target_link_libraries(teardrop-report-bench PRIVATE teardrop_ao_reference)
  target_compile_definitions(teardrop-report-bench PRIVATE TEARDROP_HAVE_AO_REFERENCE=1)
endif()
set_target_properties(teardrop-report-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
