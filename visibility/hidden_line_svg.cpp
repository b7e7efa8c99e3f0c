#include "visibility/hidden_line_svg.h"

#include "visibility/svg_writer.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace sightline::visibility {

namespace {

constexpr EdgeKind kLayerOrder[] = {
    EdgeKind::silhouette,   EdgeKind::crease,  EdgeKind::boundary,
    EdgeKind::non_manifold, EdgeKind::smooth,  EdgeKind::iso,
    EdgeKind::curve,        EdgeKind::contour, EdgeKind::intersection};

// The label as an XML id: letters, digits, '-' and '_' kept, the rest '_'.
std::string layer_id(const std::string& label) {
  std::string id;
  for (char c : label)
    id += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return id;
}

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
                            std::span<const Polyline> hidden, const HiddenLineSvgOptions& options,
                            std::span<const std::string> layers) {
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
                     [&](const Polyline& p) { return p.kind == kind && p.layer < 0; }))
      continue;
    const std::string name(edge_kind_name(kind));
    out += "<g id=\"visible-" + name + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + name +
           "\">\n";
    for (const Polyline& p : visible)
      if (p.kind == kind && p.layer < 0) polyline(p);
    out += "</g>\n";
  }
  out += "</g>\n";
  std::string dash;
  for (std::size_t i = 0; i < options.hidden_dash.size(); ++i)
    dash += (i ? " " : "") + svg_number(options.hidden_dash[i] * options.stroke_width);
  const std::string hidden_style = "stroke=\"#808080\" stroke-dasharray=\"" + dash + "\"";
  auto on_layer = [](int layer) { return [layer](const Polyline& p) { return p.layer == layer; }; };
  std::vector<std::string>
      ids;  // distinct: "pen 2" and "pen_2" get "layer-pen_2" and "layer-pen_2-2"
  for (int layer = 0; layer < static_cast<int>(layers.size()); ++layer) {
    const bool any_visible = std::any_of(visible.begin(), visible.end(), on_layer(layer));
    const bool any_hidden = std::any_of(hidden.begin(), hidden.end(), on_layer(layer));
    if (!any_visible && !any_hidden) continue;
    std::string id = "layer-" + layer_id(layers[layer]);
    for (int k = 2; std::find(ids.begin(), ids.end(), id) != ids.end(); ++k)
      id = "layer-" + layer_id(layers[layer]) + "-" + std::to_string(k);
    ids.push_back(id);
    const std::string label = svg_escaped(layers[layer]);
    out += "<g id=\"" + id + "\" inkscape:groupmode=\"layer\" inkscape:label=\"" + label +
           "\" stroke=\"#000000\" " + stroke + ">\n";
    for (const Polyline& p : visible)
      if (p.layer == layer) polyline(p);
    if (any_hidden) {
      out += "<g id=\"" + id + "-hidden\" class=\"hidden\" inkscape:groupmode=\"layer\" " +
             "inkscape:label=\"" + label + " hidden\" " + hidden_style + ">\n";
      for (const Polyline& p : hidden)
        if (p.layer == layer) polyline(p);
      out += "</g>\n";
    }
    out += "</g>\n";
  }
  if (std::any_of(hidden.begin(), hidden.end(), on_layer(-1))) {
    out +=
        "<g id=\"hidden\" class=\"hidden\" inkscape:groupmode=\"layer\" "
        "inkscape:label=\"hidden\" " +
        hidden_style + " " + stroke + ">\n";
    for (const Polyline& p : hidden)
      if (p.layer < 0) polyline(p);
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
