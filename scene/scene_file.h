#pragma once

#include <filesystem>
#include <string_view>

#include "scene/scene.h"

namespace sightline::scene {

// Parses a scene file (JSON; README.md, "Scene files"): an object with an
// "objects" list and optional "camera", "lights" and "drawing". Paths in it
// are taken relative to `folder` (the scene file's own folder); the files it
// names are read when the scene is placed (scene/compose.h). Throws core::InputError naming
// `source`, the JSON path of the bad value and the rule, e.g. "scene.json:
// objects[1].transform[2].rotate: expected [ax, ay, az, degrees], got 3
// numbers"; an unknown key is refused with the nearest known key suggested.
Scene parse_scene_file(std::string_view text, std::string_view source,
                       const std::filesystem::path& folder);

// Reads and parses a scene file (its folder is the base of its paths).
Scene read_scene_file(const std::filesystem::path& path);

// Whether JSON text is meant as a scene file: an object with an "objects" key.
// Malformed text is not.
bool looks_like_scene_file(std::string_view text);

}  // namespace sightline::scene
