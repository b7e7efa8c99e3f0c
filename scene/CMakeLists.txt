# sightline_scene: the scene model, its files (scene, curve and surface files)
# and composing it into world-space geometry for the visibility library.
add_library(sightline_scene STATIC
  json_fields.cpp
  curve_file.cpp
  surface_file.cpp
  load_mesh.cpp
  scene_file.cpp
  compose.cpp
  input_scene.cpp)
add_library(sightline::scene ALIAS sightline_scene)
sightline_public_library(sightline_scene scene)
target_link_libraries(sightline_scene
  PUBLIC sightline::fractals sightline::visibility sightline::meshing sightline::curves
  PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:sightline_warnings>)
