#pragma once

#include <string>
#include <utility>

#include <glm/glm.hpp>

namespace sightline::apps {

// "x,y,z" as a point; throws curves::InputError naming the option otherwise
// (three finite numbers are required).
glm::dvec3 parse_vec3(const std::string& text, const std::string& option);

// "AxB" as two whole numbers in [lo, hi]; throws curves::InputError naming the
// option and the rule otherwise.
std::pair<int, int> parse_size(const std::string& text, const std::string& option, int lo, int hi,
                               const std::string& example);

}  // namespace sightline::apps
