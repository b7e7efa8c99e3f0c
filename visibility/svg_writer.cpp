#include "visibility/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sightline::visibility {

std::string svg_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", value);
  std::string text = buffer;
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  if (text == "-0") text = "0";
  return text;
}

std::string svg_escaped(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

namespace {

std::string color(const Color& c) {
  auto channel = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
  return buffer;
}

std::string paint(const std::optional<Stroke>& stroke, const std::optional<Color>& fill,
                  double fill_opacity) {
  std::string out = " fill=\"" + (fill ? color(*fill) : std::string("none")) + "\"";
  if (fill && fill_opacity < 1.0) out += " fill-opacity=\"" + svg_number(fill_opacity) + "\"";
  if (!stroke) return out + " stroke=\"none\"";
  out +=
      " stroke=\"" + color(stroke->color) + "\" stroke-width=\"" + svg_number(stroke->width) + "\"";
  if (stroke->opacity < 1.0) out += " stroke-opacity=\"" + svg_number(stroke->opacity) + "\"";
  if (!stroke->dash.empty()) {
    out += " stroke-dasharray=\"";
    for (std::size_t i = 0; i < stroke->dash.size(); ++i) {
      out += (i ? " " : "") + svg_number(stroke->dash[i]);
    }
    out += "\"";
  }
  return out;
}

void write(std::string& out, const Path& path) {
  if (path.points.empty()) return;
  out += path.closed ? "<polygon points=\"" : "<polyline points=\"";
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    out += (i ? " " : "") + svg_number(path.points[i].x) + "," + svg_number(path.points[i].y);
  }
  out += "\"" + paint(path.stroke, path.fill, path.fill_opacity) +
         " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void write(std::string& out, const Circle& circle) {
  out += "<circle cx=\"" + svg_number(circle.center.x) + "\" cy=\"" + svg_number(circle.center.y) +
         "\" r=\"" + svg_number(circle.radius) + "\"" + paint(circle.stroke, circle.fill, 1.0) +
         "/>\n";
}

void write(std::string& out, const Label& label) {
  static const char* anchors[] = {"start", "middle", "end"};
  out += "<text x=\"" + svg_number(label.position.x) + "\" y=\"" + svg_number(label.position.y) +
         "\" font-size=\"" + svg_number(label.size) + "\" text-anchor=\"" +
         anchors[static_cast<int>(label.anchor)] + "\" fill=\"" + color(label.color) + "\"";
  if (label.italic) out += " font-style=\"italic\"";
  if (label.rotation != 0.0) {
    out += " transform=\"rotate(" + svg_number(-label.rotation) + " " +
           svg_number(label.position.x) + " " + svg_number(label.position.y) + ")\"";
  }
  out += ">" + svg_escaped(label.text);
  if (!label.subscript.empty()) {
    out += "<tspan font-size=\"" + svg_number(0.72 * label.size) +
           "\" font-style=\"normal\" dy=\"" + svg_number(0.3 * label.size) + "\">" +
           svg_escaped(label.subscript) + "</tspan>";
  }
  out += "</text>\n";
}

}  // namespace

std::string to_svg(const Figure& figure) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
      svg_number(figure.width) + "\" height=\"" + svg_number(figure.height) + "\" viewBox=\"0 0 " +
      svg_number(figure.width) + " " + svg_number(figure.height) +
      "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"" + color(figure.background) + "\"/>\n";
  for (const auto& item : figure.items) {
    std::visit([&](const auto& value) { write(out, value); }, item);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace sightline::visibility
