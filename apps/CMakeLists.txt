add_executable(sightline
  main.cpp
  curve_file.cpp
  curve_eval.cpp
  plot.cpp
  demo.cpp
  surface_file.cpp
  tessellate.cpp)
target_include_directories(sightline PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(sightline PRIVATE
  sightline::visibility sightline::fractals sightline::curves
  CLI11::CLI11 nlohmann_json::nlohmann_json sightline_warnings)
