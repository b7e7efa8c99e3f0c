add_library(sightline_meshing STATIC
  atomic_write.cpp
  teapot.cpp
  bezier_patch_file.cpp
  weld.cpp
  tessellate_surface.cpp
  mesh_stats.cpp
  plane_equation.cpp
  triangulate_polygon.cpp
  polygon_tables.cpp
  mesh_file.cpp
  input_file.cpp
  raster.cpp
  heightfield.cpp)
add_library(sightline::meshing ALIAS sightline_meshing)
target_include_directories(sightline_meshing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_meshing
  PUBLIC sightline::curves OpenMeshCore
  PRIVATE TBB::tbb OpenImageIO::OpenImageIO sightline_warnings)
