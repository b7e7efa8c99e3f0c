add_executable(sightline
  main.cpp
  huge_pages.cpp
  curve_eval.cpp
  plot.cpp
  demo.cpp
  tessellate.cpp
  hlr.cpp
  fractal.cpp
  render.cpp
  camera_options.cpp
  option_values.cpp)
target_include_directories(sightline PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline PRIVATE
  sightline::scene sightline::visibility sightline::fractals sightline::curves
  CLI11::CLI11 sightline_warnings)
