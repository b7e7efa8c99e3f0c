#pragma once

#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "meshing/tessellate_surface.h"

namespace sightline::apps {

// "x,y,z" as a point; throws core::InputError naming the option otherwise
// (three finite numbers are required).
glm::dvec3 parse_vec3(const std::string& text, const std::string& option);

// "x,y" as a point, likewise.
glm::dvec2 parse_vec2(const std::string& text, const std::string& option);

// Exactly `count` finite numbers separated by commas; throws
// core::InputError naming the option and showing `example` otherwise.
std::vector<double> parse_numbers(const std::string& text, const std::string& option,
                                  std::size_t count, const std::string& example);

// "AxB" as two whole numbers in [lo, hi]; throws core::InputError naming the
// option and the rule otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& option, int lo, int hi,
                               const std::string& example);

// --grid UxV as tessellation options (empty: the defaults).
meshing::TessellationOptions grid_options(const std::string& grid);

}  // namespace sightline::apps
