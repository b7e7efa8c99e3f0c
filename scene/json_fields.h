#pragma once

// Reading checked fields out of JSON documents, shared by the curve-file and
// surface-file readers. Private to those readers (sightline_apps_io): the
// only header that includes nlohmann-json, and only their .cpp files include it.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "curves/knot_vector.h"

namespace sightline::scene {

using nlohmann::json;

// The highest degree sightline evaluates from a file: de Casteljau and de Boor
// cost O(degree^2) a point, and C(n, k) stays finite in doubles to n = 1029.
constexpr int kMaxDegree = 1000;

// "null", "a boolean", "a number", "a string", "a list" or "an object".
std::string kind_of(const json& value);

// The value as a finite number, a whole number (|n| <= 10^6), or a list; each
// throws core::InputError naming `field` and what it is instead.
double number(const json& value, const std::string& field);
int integer(const json& value, const std::string& field);
const json& list(const json& value, const std::string& field);
// A list of finite numbers ("weights[2] is a string; expected a number").
std::vector<double> numbers(const json& value, const std::string& field);

// The order from the field `order_key` or `degree_key` (degree + 1; both: they
// must agree), at most kMaxDegree + 1; `fallback` when neither is given, else
// an error that says so.
int order_of(const json& object, const std::string& order_key, const std::string& degree_key,
             std::optional<int> fallback);

// A knot vector from "open" (also when `value` is null), "periodic" or a list
// of n+d+1 numbers; errors name "knots".
curves::KnotVector knot_vector(const json& value, int count, int order);

// The parsed document; throws "SOURCE: malformed JSON: ..." with the position.
json parse_json(std::string_view text, std::string_view source);

// Calls parse(entry, i) for each entry of a document that is one object, a
// list of them, or {"KEY": [...]}, and locates any core::InputError it throws:
// "SOURCE: message" or "SOURCE: KEY[i]: message".
void for_each_entry(const json& document, const std::string& key, std::string_view source,
                    const std::function<void(const json&, std::size_t)>& parse);

}  // namespace sightline::scene
