# sightline_scene: the scene model, its files (scene, curve and surface files)
# and composing it into world-space geometry for the visibility library.
add_library(sightline_scene STATIC
  json_fields.cpp
  curve_file.cpp
  surface_file.cpp
  load_mesh.cpp
  scene_file.cpp
  compose.cpp
  input_scene.cpp
  gltf_file.cpp)
add_library(sightline::scene ALIAS sightline_scene)
sightline_public_library(sightline_scene scene)
target_link_libraries(sightline_scene
  PUBLIC sightline::fractals sightline::visibility sightline::meshing sightline::curves
  PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:sightline_warnings>)

# tinygltf's implementation (Debian ships the header; scene/tinygltf_implementation.cpp
# compiles it without image decoding), third-party code without the project's
# warnings.
add_library(sightline_tinygltf OBJECT tinygltf_implementation.cpp)
target_link_libraries(sightline_tinygltf PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(sightline_tinygltf PRIVATE -w)
set_target_properties(sightline_tinygltf PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_sources(sightline_scene PRIVATE $<TARGET_OBJECTS:sightline_tinygltf>)
set(_tinygltf_options TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE)
target_compile_definitions(sightline_tinygltf PRIVATE ${_tinygltf_options})
target_compile_definitions(sightline_scene PRIVATE ${_tinygltf_options})
