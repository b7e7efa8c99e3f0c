# sightline_fractals: self-similar (Sierpinski, Koch, tree, IFS), self-affine
# (diamond-square and noise fBm terrain, clouds) and self-squaring (Mandelbrot,
# Julia by escape time and by inverse iteration) generators.
add_library(sightline_fractals STATIC
  terrain.cpp
  generator_budget.cpp
  plane_view.cpp
  midpoint_displacement.cpp
  fbm_noise.cpp
  clouds.cpp
  escape_time.cpp
  inverse_iteration.cpp
  point_density.cpp
  ifs.cpp
  sierpinski.cpp
  koch.cpp
  fractal_tree.cpp)
add_library(sightline::fractals ALIAS sightline_fractals)
sightline_public_library(sightline_fractals fractals)
target_link_libraries(sightline_fractals
  PUBLIC sightline::meshing
  PRIVATE TBB::tbb $<BUILD_INTERFACE:sightline_warnings>)
# Generated geometry must not depend on the compiler's choice to fuse a
# multiply and an add: the same seed gives the same bits everywhere.
target_compile_options(sightline_fractals PRIVATE -ffp-contract=off)
