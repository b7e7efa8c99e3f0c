add_library(sightline_curves STATIC
  bernstein.cpp
  bernstein_roots.cpp
  bezier_curve.cpp
  knot_vector.cpp
  cox_de_boor.cpp
  bspline_curve.cpp
  continuity.cpp
  catmull_rom.cpp
  cubic_interpolation.cpp
  sampling.cpp
  closest_point.cpp
  bezier_patch.cpp
  bspline_surface.cpp
  revolution.cpp
  extrusion.cpp)
add_library(sightline::curves ALIAS sightline_curves)
sightline_public_library(sightline_curves curves)
target_link_libraries(sightline_curves PUBLIC sightline::core glm::glm PRIVATE $<BUILD_INTERFACE:sightline_warnings>)

# CGAL stays private to the convex hull, in its own object library, so that its
# -frounding-math does not slow down the rest of the curves.
add_library(sightline_curves_cgal OBJECT convex_hull.cpp)
target_include_directories(sightline_curves_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_curves_cgal PRIVATE glm::glm CGAL::CGAL sightline_warnings)
target_sources(sightline_curves PRIVATE $<TARGET_OBJECTS:sightline_curves_cgal>)
target_link_libraries(sightline_curves PRIVATE $<LINK_ONLY:CGAL::CGAL>)
