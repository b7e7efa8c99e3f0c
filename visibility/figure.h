#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace sightline::visibility {

// An sRGB colour with components in [0, 1].
struct Color {
  double r = 0.0, g = 0.0, b = 0.0;
};

struct Stroke {
  Color color;
  double width = 1.0;        // pixels
  std::vector<double> dash;  // dash and gap lengths in pixels; empty: solid
  double opacity = 1.0;
};

// A polyline or polygon in image coordinates (pixels, origin top-left, y down).
struct Path {
  std::vector<glm::dvec2> points;
  bool closed = false;
  std::optional<Stroke> stroke;
  std::optional<Color> fill;
  double fill_opacity = 1.0;
};

struct Circle {
  glm::dvec2 center;
  double radius = 3.0;
  std::optional<Stroke> stroke;
  std::optional<Color> fill;
};

enum class Anchor { start, middle, end };

// Text whose baseline starts (or is centred, or ends) at `position`, with an
// optional subscript set smaller and lower, as in B_{0,3}.
struct Label {
  glm::dvec2 position;
  std::string text;
  std::string subscript;
  double size = 12.0;  // pixels
  Anchor anchor = Anchor::start;
  Color color;
  bool italic = false;
  double rotation = 0.0;  // degrees, counter-clockwise on the page
};

using FigureItem = std::variant<Path, Circle, Label>;

// A vector figure of `width` x `height` pixels: items drawn in order over the
// background. Written as SVG (svg_writer) or PNG (figure_png).
struct Figure {
  double width = 800.0;
  double height = 600.0;
  Color background{1.0, 1.0, 1.0};
  std::vector<FigureItem> items;
};

}  // namespace sightline::visibility
