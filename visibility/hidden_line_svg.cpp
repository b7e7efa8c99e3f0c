#include "visibility/hidden_line_svg.h"

#include "visibility/svg_writer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace sightline::visibility {

namespace {

constexpr EdgeKind kLayerOrder[] = {EdgeKind::silhouette,   EdgeKind::crease, EdgeKind::boundary,
                                    EdgeKind::non_manifold, EdgeKind::smooth, EdgeKind::curve};

}  // namespace

std::optional<glm::dvec2> page_size_mm(const std::string& name) {
  std::string n;
  for (char c : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (n == "a3") return glm::dvec2(297, 420);
  if (n == "a4") return glm::dvec2(210, 297);
  if (n == "a5") return glm::dvec2(148, 210);
  if (n == "letter") return glm::dvec2(215.9, 279.4);
  if (n == "legal") return glm::dvec2(215.9, 355.6);
  double w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(n.c_str(), "%lfx%lf%c", &w, &h, &tail) == 2 && w > 0 && h > 0 && w <= 10000 &&
      h <= 10000)
    return glm::dvec2(w, h);
  return std::nullopt;
}

std::string hidden_line_svg(int width, int height, std::span<const Polyline> visible,
                            std::span<const Polyline> hidden, const HiddenLineSvgOptions& options) {
  // Image pixels to output units: identity, or fitted and centred on a page.
  double scale = 1.0;
  glm::dvec2 shift(0.0);
  std::string size;
  if (options.page_mm) {
    const glm::dvec2 page = *options.page_mm;
    const glm::dvec2 room = glm::max(page - 2.0 * options.margin_mm, glm::dvec2(1e-6));
    scale = std::min(room.x / width, room.y / height);
    shift = 0.5 * (page - scale * glm::dvec2(width, height));
    size = "width=\"" + svg_number(page.x) + "mm\" height=\"" + svg_number(page.y) +
           "mm\" viewBox=\"0 0 " + svg_number(page.x) + " " + svg_number(page.y) + "\"";
  } else {
    size = "width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) +
           "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) + "\"";
  }
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "xmlns:inkscape=\"http://www.inkscape.org/namespaces/inkscape\" version=\"1.1\" " +
      size + ">\n";
  auto polyline = [&](const Polyline& p) {
    out += "<polyline points=\"";
    for (std::size_t i = 0; i < p.points.size(); ++i) {
      const glm::dvec2 q = shift + scale * p.points[i];
      out += (i ? " " : "") + svg_number(q.x) + "," + svg_number(q.y);
    }
    out += "\"/>\n";
  };
  const std::string stroke = "fill=\"none\" stroke-width=\"" + svg_number(options.stroke_width) +
                             "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  out +=
      "<g id=\"visible\" inkscape:groupmode=\"layer\" inkscape:label=\"visible\" "
      "stroke=\"#000000\" " +
      stroke + ">\n";
  for (EdgeKind kind : kLayerOrder) {
    if (std::none_of(visible.begin(), visible.end(),
                     [&](const Polyline& p) { return p.kind == kind; }))
      continue;
    const std::string name(edge_kind_name(kind));
    out += "<g id=\"visible-" + name + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + name +
           "\">\n";
    for (const Polyline& p : visible)
      if (p.kind == kind) polyline(p);
    out += "</g>\n";
  }
  out += "</g>\n";
  if (!hidden.empty()) {
    std::string dash;
    for (std::size_t i = 0; i < options.hidden_dash.size(); ++i)
      dash += (i ? " " : "") + svg_number(options.hidden_dash[i] * options.stroke_width);
    out +=
        "<g id=\"hidden\" class=\"hidden\" inkscape:groupmode=\"layer\" "
        "inkscape:label=\"hidden\" stroke=\"#808080\" stroke-dasharray=\"" +
        dash + "\" " + stroke + ">\n";
    for (const Polyline& p : hidden) polyline(p);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

Figure hidden_line_figure(int width, int height, std::span<const Polyline> visible,
                          std::span<const Polyline> hidden, double stroke_width) {
  Figure figure;
  figure.width = width;
  figure.height = height;
  for (const Polyline& p : hidden)
    figure.items.push_back(Path{p.points, false,
                                Stroke{{0.55, 0.55, 0.55}, 0.7 * stroke_width, {4.0, 3.0}, 1.0},
                                std::nullopt});
  for (const Polyline& p : visible)
    figure.items.push_back(
        Path{p.points, false, Stroke{{0, 0, 0}, stroke_width, {}, 1.0}, std::nullopt});
  return figure;
}

}  // namespace sightline::visibility
