# citygen/: the generated Rungholt-class city (docs/city.md), a library of its own: the engine
# core does not need it; the CLI (gen-city), the benches, the report and the tests link it.
add_library(teardrop_citygen STATIC
  CityGenerator.cpp
  city/Atlas.cpp
  city/Boats.cpp
  city/Buildings.cpp
  city/Cells.cpp
  city/Details.cpp
  city/Mesher.cpp
  city/ObjWriter.cpp
  city/Random.cpp
  city/StreetView.cpp
  city/Streets.cpp
  city/Terrain.cpp
  city/Town.cpp
)
target_include_directories(teardrop_citygen PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(teardrop_citygen PUBLIC teardrop_engine)
