#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "visibility/figure.h"

namespace sightline::visibility {

struct PlaneFigureOptions {
  double width = 800.0;  // pixels; the height follows the shapes' aspect
  bool closed = true;    // polygons (true) or open polylines
  bool filled = false;   // filled (closed shapes) or stroked
  Color color{0.10, 0.22, 0.45};
  double stroke_width = 1.2;
  std::string title;  // above the shapes, if any
};

// Shapes of the plane (polygons or polylines in plane units, y up) fitted into
// a figure `width` pixels wide with a margin, y turned down as in every
// figure: how the 2D fractals (gasket, Koch curve, snowflake) are drawn.
Figure plane_figure(const std::vector<std::vector<glm::dvec2>>& shapes,
                    const PlaneFigureOptions& options = {});

}  // namespace sightline::visibility
