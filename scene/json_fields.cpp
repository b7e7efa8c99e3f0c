#include "scene/json_fields.h"

#include <cmath>

#include "core/input_error.h"

namespace sightline::scene {

using core::InputError;

std::string kind_of(const json& value) {
  if (value.is_null()) return "null";
  if (value.is_boolean()) return "a boolean";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  if (value.is_array()) return "a list";
  return "an object";
}

double number(const json& value, const std::string& field) {
  if (!value.is_number()) {
    throw core::InputError(field + " is " + kind_of(value) + "; expected a number");
  }
  const double v = value.get<double>();
  if (!std::isfinite(v)) {
    throw core::InputError(field + " = " + core::format_number(v) + " is not finite");
  }
  return v;
}

int integer(const json& value, const std::string& field) {
  const double v = number(value, field);
  if (v != std::floor(v)) {
    throw core::InputError(field + " = " + core::format_number(v) + " is not a whole number");
  }
  if (std::abs(v) > 1e6) {
    throw core::InputError(field + " = " + core::format_number(v) + " is out of range");
  }
  return static_cast<int>(v);
}

const json& list(const json& value, const std::string& field) {
  if (!value.is_array())
    throw core::InputError(field + " is " + kind_of(value) + "; expected a list");
  return value;
}

std::vector<double> numbers(const json& value, const std::string& field) {
  std::vector<double> result;
  for (std::size_t i = 0; i < list(value, field).size(); ++i) {
    result.push_back(number(value[i], field + "[" + std::to_string(i) + "]"));
  }
  return result;
}

int order_of(const json& object, const std::string& order_key, const std::string& degree_key,
             std::optional<int> fallback) {
  const bool has_order = object.contains(order_key);
  const bool has_degree = object.contains(degree_key);
  int order = fallback.value_or(0);
  if (has_order && has_degree) {
    const int d = integer(object[order_key], order_key);
    const int p = integer(object[degree_key], degree_key);
    if (d != p + 1) {
      throw core::InputError(order_key + " = " + std::to_string(d) + " and " + degree_key + " = " +
                             std::to_string(p) + " disagree; the order is the degree plus one");
    }
    order = d;
  } else if (has_order) {
    order = integer(object[order_key], order_key);
  } else if (has_degree) {
    const int p = integer(object[degree_key], degree_key);
    if (p < 1) {
      throw core::InputError(degree_key + " = " + std::to_string(p) +
                             " is below 1; the degree p = d-1 must satisfy 1 <= p <= n");
    }
    order = p + 1;
  } else if (!fallback) {
    throw core::InputError(order_key + " (or " + degree_key + ") is missing");
  }
  if (order > kMaxDegree + 1) {
    throw core::InputError(order_key + ": order d = " + std::to_string(order) + " (degree " +
                           std::to_string(order - 1) + ") exceeds the highest degree sightline " +
                           "evaluates, " + std::to_string(kMaxDegree));
  }
  return order;
}

curves::KnotVector knot_vector(const json& value, int count, int order) {
  if (value.is_null() || value == "open") return curves::KnotVector::open(count, order);
  if (value == "periodic") return curves::KnotVector::periodic(count, order);
  if (value.is_string()) {
    throw core::InputError(
        "knots = \"" + value.get<std::string>() +
        "\" is not a knot kind; expected \"periodic\", \"open\" or a list of numbers");
  }
  return curves::KnotVector::nonuniform(numbers(value, "knots"), count, order);
}

json parse_json(std::string_view text, std::string_view source) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& error) {
    // nlohmann's messages start "[json.exception.parse_error.101] parse error at line 3, ...".
    const std::string message = error.what();
    const auto brackets = message.find("] ");
    throw core::InputError(
        std::string(source) + ": malformed JSON: " +
        (brackets == std::string::npos ? message : message.substr(brackets + 2)));
  }
}

void for_each_entry(const json& document, const std::string& key, std::string_view source,
                    const std::function<void(const json&, std::size_t)>& parse) {
  const std::string src(source);
  const json* entries = nullptr;
  if (document.is_object() && document.contains(key)) {
    if (document.size() != 1) {
      throw core::InputError(src + ": a file with \"" + key + "\" holds nothing else");
    }
    entries = &document[key];
    if (!entries->is_array()) {
      throw core::InputError(src + ": " + key + " is " + kind_of(*entries) + "; expected a list");
    }
  } else if (document.is_array()) {
    entries = &document;
  }
  if (!entries) {
    try {
      parse(document, 0);
    } catch (const core::InputError& error) {
      throw error.in(src);
    }
    return;
  }
  if (entries->empty()) throw core::InputError(src + ": the list of " + key + " is empty");
  for (std::size_t i = 0; i < entries->size(); ++i) {
    try {
      parse((*entries)[i], i);
    } catch (const core::InputError& error) {
      throw error.in(src + ": " + key + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace sightline::scene
