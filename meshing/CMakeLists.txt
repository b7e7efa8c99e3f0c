add_library(sightline_meshing STATIC
  teapot.cpp
  bezier_patch_file.cpp
  polyhedron.cpp
  weld.cpp
  tessellate_surface.cpp
  mesh_stats.cpp
  plane_equation.cpp
  triangulate_polygon.cpp
  polygon_tables.cpp
  mesh_tokens.cpp
  obj_file.cpp
  off_file.cpp
  ply_file.cpp
  stl_file.cpp
  mesh_file.cpp
  image_container.cpp
  raster.cpp
  raster_crop.cpp
  heightfield.cpp)
add_library(sightline::meshing ALIAS sightline_meshing)
sightline_public_library(sightline_meshing meshing)
target_link_libraries(sightline_meshing
  PUBLIC sightline::core sightline::curves OpenMeshCore
  PRIVATE TBB::tbb ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:sightline_warnings>)

# OpenImageIO in a module loaded on first use (see raster_codec.h): commands
# that read or write no image do not pay for its 250 libraries at start-up.
add_library(sightline_raster_codec MODULE raster_codec.cpp ${PROJECT_SOURCE_DIR}/core/big_vector.cpp)
target_include_directories(sightline_raster_codec PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_raster_codec PRIVATE OpenImageIO::OpenImageIO sightline_warnings)
set_target_properties(sightline_raster_codec PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${SIGHTLINE_CODEC_DIR})
add_dependencies(sightline_meshing sightline_raster_codec)
# Where to find the module: in CODEC_DIR one or two folders above the
# executable (the build tree and an installed bin/ alike put it there), else
# where it is installed. Nothing names the build tree.
target_compile_definitions(sightline_meshing PRIVATE
  SIGHTLINE_RASTER_CODEC_DIR="${SIGHTLINE_CODEC_DIR}"
  SIGHTLINE_RASTER_CODEC_INSTALLED="${CMAKE_INSTALL_PREFIX}/${SIGHTLINE_CODEC_DIR}")
