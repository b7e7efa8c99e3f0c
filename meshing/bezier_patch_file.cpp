#include "meshing/bezier_patch_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/input_error.h"
#include "core/input_file.h"

namespace sightline::meshing {

using core::InputError;

namespace {

// The text as numbered, non-blank lines split into whitespace tokens.
struct Line {
  int number;
  std::vector<std::string_view> tokens;
};

std::vector<Line> lines_of(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    ++number;
    std::string_view line = text.substr(start, end - start);
    Line parsed{number, {}};
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && core::is_space(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !core::is_space(line[j])) ++j;
      if (j > i) parsed.tokens.push_back(line.substr(i, j - i));
      i = j;
    }
    if (!parsed.tokens.empty()) lines.push_back(std::move(parsed));
    start = end + 1;
  }
  return lines;
}

std::string where(std::string_view source, int line) {
  return std::string(source) + ":" + std::to_string(line);
}

long integer(std::string_view token, std::string_view source, int line, const char* what) {
  long value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    throw core::InputError(where(source, line) + ": " + what + " '" + std::string(token) +
                           "' is not a whole number");
  }
  return value;
}

double number(std::string_view token, std::string_view source, int line) {
  double value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    throw core::InputError(where(source, line) + ": '" + std::string(token) + "' is not a number");
  }
  if (!std::isfinite(value)) {
    throw core::InputError(where(source, line) + ": coordinate " + std::string(token) +
                           " is not finite");
  }
  return value;
}

}  // namespace

std::vector<curves::BezierPatch> parse_bezier_patches(std::string_view text,
                                                      std::string_view source) {
  const auto lines = lines_of(text);
  if (lines.empty()) throw core::InputError(std::string(source) + ": the file is empty");
  std::size_t at = 0;
  const Line& header = lines[at++];
  if (header.tokens.size() != 1) {
    throw core::InputError(where(source, header.number) +
                           ": expected the number of patches alone on the first line");
  }
  const long count = integer(header.tokens[0], source, header.number, "patch count");
  // Each patch needs at least a degree line and 4 point lines.
  if (count < 1 || static_cast<std::size_t>(count) > (lines.size() - 1) / 5) {
    throw core::InputError(where(source, header.number) + ": patch count " + std::to_string(count) +
                           " is impossible for a file of " + std::to_string(lines.size()) +
                           " lines (each patch needs a degree line and at least 4 point lines)");
  }
  std::vector<curves::BezierPatch> patches;
  patches.reserve(count);
  for (long p = 0; p < count; ++p) {
    if (at >= lines.size()) {
      throw core::InputError(std::string(source) + ": the file ends after " + std::to_string(p) +
                             " of " + std::to_string(count) + " patches");
    }
    const Line& degrees = lines[at++];
    if (degrees.tokens.size() != 2) {
      throw core::InputError(where(source, degrees.number) +
                             ": expected the degrees \"m n\" of patch " + std::to_string(p + 1) +
                             ", found " + std::to_string(degrees.tokens.size()) + " values");
    }
    const long m = integer(degrees.tokens[0], source, degrees.number, "degree");
    const long n = integer(degrees.tokens[1], source, degrees.number, "degree");
    if (m < 1 || n < 1 || m > 64 || n > 64) {
      throw core::InputError(where(source, degrees.number) + ": degrees " + std::to_string(m) +
                             " x " + std::to_string(n) + " of patch " + std::to_string(p + 1) +
                             " are out of range; each must be between 1 and 64");
    }
    const std::size_t needed = static_cast<std::size_t>((m + 1) * (n + 1));
    if (lines.size() - at < needed) {
      throw core::InputError(std::string(source) + ": the file ends inside patch " +
                             std::to_string(p + 1) + ", which needs " + std::to_string(needed) +
                             " control points");
    }
    std::vector<glm::dvec3> points(needed);
    for (auto& point : points) {
      const Line& line = lines[at++];
      if (line.tokens.size() != 3) {
        throw core::InputError(where(source, line.number) + ": expected 3 numbers x y z, found " +
                               std::to_string(line.tokens.size()));
      }
      for (int c = 0; c < 3; ++c) point[c] = number(line.tokens[c], source, line.number);
    }
    patches.emplace_back(static_cast<int>(m), static_cast<int>(n), std::move(points));
  }
  if (at < lines.size()) {
    throw core::InputError(where(source, lines[at].number) +
                           ": unexpected text after the last of " + std::to_string(count) +
                           " patches");
  }
  return patches;
}

std::vector<curves::BezierPatch> read_bezier_patches(const std::filesystem::path& path) {
  return parse_bezier_patches(core::read_input_file(path, "Bezier patch"), path.string());
}

std::string format_bezier_patches(std::span<const curves::BezierPatch> patches) {
  std::string out = std::to_string(patches.size()) + "\n";
  char buffer[96];
  for (const auto& patch : patches) {
    out += std::to_string(patch.degree_u()) + " " + std::to_string(patch.degree_v()) + "\n";
    for (const auto& p : patch.points()) {
      std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
      out += buffer;
    }
  }
  return out;
}

}  // namespace sightline::meshing
