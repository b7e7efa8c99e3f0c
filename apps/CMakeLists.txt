# The readers of the program's own file formats (curve and surface files), a
# library so that the fuzz targets drive exactly the code the program runs.
add_library(sightline_apps_io STATIC
  json_fields.cpp
  curve_file.cpp
  surface_file.cpp)
target_include_directories(sightline_apps_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_apps_io
  PUBLIC sightline::curves sightline::meshing
  PRIVATE nlohmann_json::nlohmann_json sightline_warnings)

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
  mesh_input.cpp
  camera_options.cpp
  option_values.cpp)
target_include_directories(sightline PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline PRIVATE
  sightline_apps_io sightline::visibility sightline::fractals sightline::curves
  CLI11::CLI11 sightline_warnings)
