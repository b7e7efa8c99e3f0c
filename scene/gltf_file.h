#pragma once

#include <filesystem>
#include <string_view>

#include "scene/scene.h"

namespace sightline::scene {

// Reads a glTF 2.0 model (.gltf with its buffers, or .glb) as a scene: the
// default scene's node hierarchy (TRS or matrix transforms) under one root
// node turning glTF's +y up into sightline's +z up (90 degrees about x, as
// Blender's importer turns it); each mesh's triangle primitives (indexed or
// not; strips and fans as triangles; points and lines left out) as meshes
// with their vertex normals, each primitive's base colour factor as its
// material; the first camera, and KHR_lights_punctual lights (directional as
// suns, point and spot lights as point lights falling off as intensity / d^2)
// where the nodes place them. Images are never decoded. Every accessor, buffer
// view and index is checked against its buffer before use. Throws
// core::InputError naming the file and what is wrong ("robot.glb:
// accessors[3]: reads bytes 0..1224 of buffer view 1, which holds 1200").
Scene read_gltf(const std::filesystem::path& path);

// The same for the bytes of a file; `source` names it in errors and
// `folder` is where external buffers are looked for (empty: none may be).
Scene parse_gltf(std::string_view bytes, std::string_view source,
                 const std::filesystem::path& folder);

// Whether the path is a glTF model (.gltf, .glb; any case).
bool is_gltf_path(const std::filesystem::path& path);

}  // namespace sightline::scene
