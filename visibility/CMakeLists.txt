add_library(sightline_visibility STATIC
  svg_writer.cpp
  figure_png.cpp
  figure_file.cpp
  curve_plot.cpp
  plane_figure.cpp
  camera.cpp
  clip.cpp
  edge_selection.cpp
  face_table.cpp
  contour_lines.cpp
  image_grid.cpp
  projected_scene.cpp
  intersecting_faces.cpp
  intersection_lines.cpp
  hatching.cpp
  line_drawing.cpp
  appel.cpp
  roberts.cpp
  chain_polylines.cpp
  haloed_lines.cpp
  hillshade.cpp
  hidden_line_svg.cpp
  line_drawing_file.cpp
  colour_ramp.cpp
  shading.cpp
  solvers.cpp
  z_buffer.cpp
  a_buffer.cpp
  bvh.cpp
  ray_casting.cpp
  warnock.cpp
  watkins_scanline.cpp
  polygon_piece.cpp
  depth_sort.cpp
  bsp_tree.cpp
  weiler_atherton.cpp
  render.cpp
  world.cpp
  framing.cpp
  view_culling.cpp
  visible_line_algorithms.cpp)
add_library(sightline::visibility ALIAS sightline_visibility)
sightline_public_library(sightline_visibility visibility)
target_link_libraries(sightline_visibility
  PUBLIC sightline::meshing sightline::core
  PRIVATE PkgConfig::CAIRO TBB::tbb $<BUILD_INTERFACE:sightline_warnings>)

# CGAL stays private to the exact predicates, in their own object library, so
# that its -frounding-math does not slow down the rest of the visibility code.
add_library(sightline_visibility_cgal OBJECT predicates.cpp)
target_include_directories(sightline_visibility_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_visibility_cgal PRIVATE glm::glm CGAL::CGAL sightline_warnings)
target_sources(sightline_visibility PRIVATE $<TARGET_OBJECTS:sightline_visibility_cgal>)
target_link_libraries(sightline_visibility PRIVATE $<LINK_ONLY:CGAL::CGAL>)
