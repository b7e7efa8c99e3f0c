#include "visibility/plane_figure.h"

#include <algorithm>
#include <cmath>

namespace sightline::visibility {

Figure plane_figure(const std::vector<std::vector<glm::dvec2>>& shapes,
                    const PlaneFigureOptions& options) {
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const auto& shape : shapes)
    for (const auto& p : shape) lo = glm::min(lo, p), hi = glm::max(hi, p);
  if (!(lo.x <= hi.x)) lo = hi = glm::dvec2(0.0);
  const double margin = 0.04 * options.width, top = options.title.empty() ? margin : 48.0;
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  const double scale = (options.width - 2.0 * margin) / std::max(hi.x - lo.x, 1e-3 * extent);
  Figure figure;
  figure.width = options.width;
  figure.height = std::ceil((hi.y - lo.y) * scale + margin + top);
  for (const auto& shape : shapes) {
    Path path;
    for (const auto& p : shape)
      path.points.push_back({margin + (p.x - lo.x) * scale, top + (hi.y - p.y) * scale});
    path.closed = options.closed;
    if (options.filled && options.closed) {
      path.fill = options.color;
    } else {
      path.stroke = Stroke{options.color, options.stroke_width, {}, 1.0};
    }
    figure.items.push_back(std::move(path));
  }
  if (!options.title.empty()) {
    Label label;
    label.position = {options.width / 2, 28.0};
    label.text = options.title;
    label.size = 16.0;
    label.anchor = Anchor::middle;
    figure.items.push_back(std::move(label));
  }
  return figure;
}

}  // namespace sightline::visibility
