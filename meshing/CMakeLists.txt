add_library(sightline_meshing STATIC
  atomic_write.cpp
  big_vector.cpp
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
  image_container.cpp
  raster.cpp
  heightfield.cpp)
add_library(sightline::meshing ALIAS sightline_meshing)
target_include_directories(sightline_meshing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_meshing
  PUBLIC sightline::core sightline::curves OpenMeshCore
  PRIVATE TBB::tbb ${CMAKE_DL_LIBS} sightline_warnings)

# OpenImageIO in a module loaded on first use (see raster_codec.h): commands
# that read or write no image do not pay for its 250 libraries at start-up.
add_library(sightline_raster_codec MODULE raster_codec.cpp big_vector.cpp)
target_include_directories(sightline_raster_codec PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_raster_codec PRIVATE OpenImageIO::OpenImageIO sightline_warnings)
set_target_properties(sightline_raster_codec PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden)
add_dependencies(sightline_meshing sightline_raster_codec)
target_compile_definitions(sightline_meshing PRIVATE
  SIGHTLINE_RASTER_CODEC_PATH="$<TARGET_FILE:sightline_raster_codec>")
