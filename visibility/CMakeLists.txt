add_library(sightline_visibility STATIC
  svg_writer.cpp
  figure_png.cpp
  figure_file.cpp
  curve_plot.cpp)
add_library(sightline::visibility ALIAS sightline_visibility)
target_include_directories(sightline_visibility PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline_visibility
  PUBLIC sightline::meshing
  PRIVATE PkgConfig::CAIRO sightline_warnings)
