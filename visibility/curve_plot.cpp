// Curve plots in the manner of lecture notes: axes with "nice" ticks
// (Heckbert, "Nice numbers for graph labels", Graphics Gems 1990), the curve
// over its control polygon and convex hull, knots marked, and blending
// functions by level of the Cox-de Boor recursion.
#include "visibility/curve_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "curves/bernstein.h"
#include "curves/convex_hull.h"
#include "curves/cox_de_boor.h"
#include "curves/sampling.h"

namespace sightline::visibility {

namespace {

const Color kPalette[] = {{0.122, 0.467, 0.706}, {0.839, 0.153, 0.157}, {0.173, 0.627, 0.173},
                          {0.580, 0.404, 0.741}, {1.000, 0.498, 0.055}, {0.549, 0.337, 0.294},
                          {0.890, 0.467, 0.761}, {0.090, 0.745, 0.812}, {0.737, 0.741, 0.133},
                          {0.498, 0.498, 0.498}};
const Color kInk{0.15, 0.15, 0.15};
const Color kGrid{0.90, 0.90, 0.90};
const Color kMuted{0.45, 0.45, 0.45};
const Color kJoint{1.0, 0.86, 0.2};

Stroke solid(Color color, double width) {
  return Stroke{color, width, {}, 1.0};
}

Color palette(std::size_t i) {
  return kPalette[i % std::size(kPalette)];
}

constexpr double kLeft = 70.0;
constexpr double kInner = 600.0;
constexpr double kLegend = 210.0;
constexpr double kTitle = 42.0;
constexpr double kBottom = 48.0;

// Heckbert's nice number: 1, 2 or 5 times a power of ten, the nearest to x
// or the least at or above it.
enum class Nice { nearest, at_least };
double nice_number(double x, Nice nice) {
  const double exponent = std::floor(std::log10(x));
  const double f = x / std::pow(10.0, exponent);
  const double m = nice == Nice::nearest ? (f < 1.5 ? 1
                                            : f < 3 ? 2
                                            : f < 7 ? 5
                                                    : 10)
                                         : (f <= 1   ? 1
                                            : f <= 2 ? 2
                                            : f <= 5 ? 5
                                                     : 10);
  return m * std::pow(10.0, exponent);
}

struct Ticks {
  std::vector<double> values;
  int decimals = 0;
};

Ticks nice_ticks(double lo, double hi, int count) {
  Ticks ticks;
  const double step =
      nice_number(nice_number(hi - lo, Nice::at_least) / (count - 1), Nice::nearest);
  ticks.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
    ticks.values.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return ticks;
}

std::string tick_text(double value, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// A panel: a rectangle of the figure and the data window it shows.
struct Frame {
  double left, top, width, height;
  double x0, x1, y0, y1;
  glm::dvec2 map(const glm::dvec2& p) const {
    return {left + (p.x - x0) / (x1 - x0) * width, top + (y1 - p.y) / (y1 - y0) * height};
  }
};

Path line(std::vector<glm::dvec2> points, Color color, double width,
          std::vector<double> dash = {}) {
  Path path;
  path.points = std::move(points);
  path.stroke = Stroke{color, width, std::move(dash), 1.0};
  return path;
}

Label text(glm::dvec2 at, std::string value, double size, Anchor anchor, Color color = kInk,
           std::string subscript = {}, bool italic = false) {
  Label label;
  label.position = at;
  label.text = std::move(value);
  label.subscript = std::move(subscript);
  label.size = size;
  label.anchor = anchor;
  label.color = color;
  label.italic = italic;
  return label;
}

void draw_axes(Figure& figure, const Frame& frame, const std::string& x_label,
               const std::string& y_label, const std::string& title) {
  const Ticks xt = nice_ticks(frame.x0, frame.x1, 7);
  const Ticks yt = nice_ticks(frame.y0, frame.y1, 6);
  const double right = frame.left + frame.width;
  const double bottom = frame.top + frame.height;
  for (double x : xt.values) {
    const double px = frame.map({x, 0}).x;
    figure.items.push_back(line({{px, frame.top}, {px, bottom}}, kGrid, 1.0));
    figure.items.push_back(line({{px, bottom}, {px, bottom + 5}}, kInk, 1.0));
    figure.items.push_back(text({px, bottom + 19}, tick_text(x, xt.decimals), 12, Anchor::middle));
  }
  for (double y : yt.values) {
    const double py = frame.map({0, y}).y;
    figure.items.push_back(line({{frame.left, py}, {right, py}}, kGrid, 1.0));
    figure.items.push_back(line({{frame.left - 5, py}, {frame.left, py}}, kInk, 1.0));
    figure.items.push_back(
        text({frame.left - 8, py + 4}, tick_text(y, yt.decimals), 12, Anchor::end));
  }
  Path box =
      line({{frame.left, frame.top}, {right, frame.top}, {right, bottom}, {frame.left, bottom}},
           kInk, 1.2);
  box.closed = true;
  figure.items.push_back(box);
  figure.items.push_back(text({frame.left + frame.width / 2, bottom + 40}, x_label, 14,
                              Anchor::middle, kInk, {}, true));
  Label y = text({frame.left - 48, frame.top + frame.height / 2}, y_label, 14, Anchor::middle, kInk,
                 {}, true);
  y.rotation = 90.0;
  figure.items.push_back(y);
  figure.items.push_back(text({frame.left, frame.top - 14}, title, 16, Anchor::start));
}

struct LegendEntry {
  std::string text;
  std::string subscript;
  Color color;
  enum class Kind { line, dashed, point, area, knot, joint, text } kind = Kind::line;
};

void draw_legend(Figure& figure, const Frame& frame, const std::vector<LegendEntry>& entries) {
  const double x = frame.left + frame.width + 18;
  double y = frame.top + 10;
  for (const auto& entry : entries) {
    const double mid = y + 8;
    switch (entry.kind) {
      case LegendEntry::Kind::line:
        figure.items.push_back(line({{x, mid}, {x + 26, mid}}, entry.color, 2.5));
        break;
      case LegendEntry::Kind::dashed:
        figure.items.push_back(line({{x, mid}, {x + 26, mid}}, entry.color, 1.2, {5, 3}));
        break;
      case LegendEntry::Kind::point:
        figure.items.push_back(Circle{{x + 13, mid}, 3.5, solid(entry.color, 1.5), Color{1, 1, 1}});
        break;
      case LegendEntry::Kind::area: {
        Path area = line({{x, mid - 6}, {x + 26, mid - 6}, {x + 26, mid + 6}, {x, mid + 6}},
                         entry.color, 1.0, {3, 2});
        area.closed = true;
        area.fill = entry.color;
        area.fill_opacity = 0.12;
        figure.items.push_back(area);
        break;
      }
      case LegendEntry::Kind::knot:
        figure.items.push_back(Circle{{x + 13, mid}, 3.0, std::nullopt, entry.color});
        break;
      case LegendEntry::Kind::joint: {
        Path mark = line({{x + 13, mid - 5}, {x + 18, mid}, {x + 13, mid + 5}, {x + 8, mid}},
                         entry.color, 1.3);
        mark.closed = true;
        mark.fill = kJoint;
        figure.items.push_back(mark);
        break;
      }
      case LegendEntry::Kind::text:
        break;
    }
    figure.items.push_back(
        text({x + 34, mid + 4.5}, entry.text, 13, Anchor::start, kInk, entry.subscript));
    y += 22;
  }
}

template <glm::length_t N>
glm::dvec2 pick(const glm::vec<N, double>& p, PlotAxes axes) {
  double z = 0.0;
  if constexpr (N == 3) z = p.z;
  switch (axes) {
    case PlotAxes::xz:
      return {p.x, z};
    case PlotAxes::yz:
      return {p.y, z};
    case PlotAxes::xy:
      break;
  }
  return {p.x, p.y};
}

template <class Curve>
std::vector<glm::dvec2> sampled(const Curve& curve, PlotAxes axes, double tolerance) {
  std::vector<glm::dvec2> polyline;
  for (const auto& s : curves::sample_adaptive(curve, tolerance))
    polyline.push_back(pick(s.point, axes));
  return polyline;
}

// C, C', C'' as 3D vectors (z = 0 in 2D).
template <glm::length_t N>
std::array<glm::dvec3, 3> xyz(const std::vector<glm::vec<N, double>>& d) {
  std::array<glm::dvec3, 3> out{};
  for (std::size_t k = 0; k < out.size() && k < d.size(); ++k) {
    for (int i = 0; i < static_cast<int>(N); ++i) out[k][i] = d[k][i];
  }
  return out;
}

// How a joint reads on the plot: "C2", "C1", "C0", "C0 G1" (geometric
// continuity higher than the parametric), "break" (not even C0).
std::string joint_text(const curves::JointContinuity& c) {
  if (c.parametric < 0) return "break";
  std::string text = "C" + std::to_string(c.parametric);
  if (c.geometric > c.parametric) text += " G" + std::to_string(c.geometric);
  return text;
}

void draw_joint(Figure& figure, const glm::dvec2& at, const curves::JointContinuity& c) {
  Path mark = line({at + glm::dvec2(0, -5), at + glm::dvec2(5, 0), at + glm::dvec2(0, 5),
                    at + glm::dvec2(-5, 0)},
                   kInk, 1.3);
  mark.closed = true;
  mark.fill = kJoint;
  figure.items.push_back(mark);
  figure.items.push_back(text(at + glm::dvec2(0, -10), joint_text(c), 12, Anchor::middle));
}

template <glm::length_t N>
double default_tolerance(std::span<const glm::vec<N, double>> points) {
  glm::vec<N, double> lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = glm::length(hi - lo);
  return extent > 0.0 ? 1e-4 * extent : 1e-6;
}

// Draws the panel of curves with its top at `top`; returns its frame's bottom.
double draw_curve_panel(Figure& figure, std::span<const PlotCurve> curves,
                        const PlotOptions& options, double top) {
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (const auto& c : curves) {
    for (const auto& p : c.polyline) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (const auto& extra : c.extra_polylines) {
      for (const auto& p : extra) lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    for (const auto& p : c.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  glm::dvec2 size = hi - lo;
  const double extent = std::max({size.x, size.y, 1e-9});
  size = glm::max(size, glm::dvec2(0.05 * extent));
  const glm::dvec2 centre = 0.5 * (lo + hi);
  // Equal scales on both axes: the panel's height follows the data's aspect.
  const double margin = 1.12;
  const double height = std::clamp(kInner * size.y / size.x, 0.45 * kInner, kInner);
  const double scale = std::min(kInner / (margin * size.x), height / (margin * size.y));
  const glm::dvec2 half(0.5 * kInner / scale, 0.5 * height / scale);
  Frame frame{kLeft,
              top,
              kInner,
              height,
              centre.x - half.x,
              centre.x + half.x,
              centre.y - half.y,
              centre.y + half.y};
  draw_axes(figure, frame, options.x_label, options.y_label, options.title);

  std::vector<LegendEntry> legend;
  bool any_hull = false;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const auto& c = curves[i];
    const Color color = palette(i);
    std::vector<glm::dvec2> mapped;
    for (const auto& p : c.points) mapped.push_back(frame.map(p));
    // Curves that share their control points share one hull and one polygon.
    const bool repeated =
        std::any_of(curves.begin(), curves.begin() + i,
                    [&](const PlotCurve& other) { return other.points == c.points; });
    if (options.convex_hull && mapped.size() >= 3 && !repeated) {
      any_hull = true;
      Path hull = line(curves::convex_hull(c.points), color, 0.8, {3, 3});
      for (auto& p : hull.points) p = frame.map(p);
      hull.closed = true;
      hull.fill = color;
      hull.fill_opacity = 0.07;
      figure.items.push_back(hull);
    }
    if (options.control_polygon && !c.interpolates && !repeated && !mapped.empty()) {
      figure.items.push_back(line(mapped, kMuted, 1.1, {6, 4}));
    }
    for (const auto& extra : c.extra_polylines) {
      std::vector<glm::dvec2> mapped_line;
      for (const auto& p : extra) mapped_line.push_back(frame.map(p));
      figure.items.push_back(line(mapped_line, color, 0.9));
    }
    std::vector<glm::dvec2> polyline;
    for (const auto& p : c.polyline) polyline.push_back(frame.map(p));
    if (!polyline.empty()) figure.items.push_back(line(polyline, color, 2.4));
    if (options.knots) {
      for (const auto& k : c.knot_points) {
        figure.items.push_back(Circle{frame.map(k), 3.0, solid(Color{1, 1, 1}, 1.0), color});
      }
    }
    for (std::size_t k = 0; k < mapped.size(); ++k) {
      if (c.interpolates) {
        figure.items.push_back(Circle{mapped[k], 4.0, solid(Color{1, 1, 1}, 1.2), kInk});
      } else if (options.control_polygon) {
        figure.items.push_back(Circle{mapped[k], 3.8, solid(kInk, 1.3), Color{1, 1, 1}});
      }
    }
    if (curves.size() == 1 && mapped.size() <= 16 && (options.control_polygon || c.interpolates)) {
      for (std::size_t k = 0; k < mapped.size(); ++k) {
        figure.items.push_back(text(mapped[k] + glm::dvec2(7, -7), c.interpolates ? "q" : "p", 13,
                                    Anchor::start, kInk, std::to_string(k), true));
      }
    }
    legend.push_back({c.name, {}, color, LegendEntry::Kind::line});
  }
  // The joints last, over every curve.
  bool any_joint = false;
  if (options.joints) {
    for (std::size_t i = 0; i < curves.size(); ++i) {
      for (const auto& joint : curves[i].joints)
        draw_joint(figure, frame.map(joint.point), joint.continuity);
      any_joint = any_joint || !curves[i].joints.empty();
      if (i == 0) continue;
      const auto c = curves::classify_joint<3>(curves[i - 1].end, curves[i].start);
      if (c.parametric < 0) continue;  // the curves do not meet
      draw_joint(figure, frame.map({curves[i].start[0].x, curves[i].start[0].y}), c);
      any_joint = true;
    }
  }
  const bool any_control = std::any_of(curves.begin(), curves.end(), [](const PlotCurve& c) {
    return !c.interpolates && !c.points.empty();
  });
  const bool any_data =
      std::any_of(curves.begin(), curves.end(), [](const PlotCurve& c) { return c.interpolates; });
  if (options.control_polygon && any_control) {
    legend.push_back({"control polygon", {}, kMuted, LegendEntry::Kind::dashed});
    legend.push_back({"control points", {}, kInk, LegendEntry::Kind::point});
  }
  if (any_data) legend.push_back({"data points", {}, kInk, LegendEntry::Kind::knot});
  if (any_hull) legend.push_back({"convex hull", {}, palette(0), LegendEntry::Kind::area});
  const bool any_knots = std::any_of(curves.begin(), curves.end(),
                                     [](const PlotCurve& c) { return !c.knot_points.empty(); });
  if (options.knots && any_knots) {
    legend.push_back({"knot points", {}, palette(0), LegendEntry::Kind::knot});
  }
  if (any_joint) legend.push_back({"joint: C parametric,", {}, kInk, LegendEntry::Kind::joint});
  if (any_joint) legend.push_back({"G geometric continuity", {}, kInk, LegendEntry::Kind::text});
  draw_legend(figure, frame, legend);
  return frame.top + frame.height;
}

std::string knot_summary(const curves::KnotVector& knots) {
  const char* kinds[] = {"periodic", "open", "non-uniform"};
  std::string out = std::string(kinds[static_cast<int>(knots.kind())]) + " knots {";
  for (int j = 0; j < knots.size(); ++j) {
    if (knots.size() > 14 && j == 6) {
      out += ", ...";
      j = knots.size() - 3;
      continue;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", knots[j]);
    out += (j ? ", " : "") + std::string(buffer);
  }
  return out + "}";
}

// One panel of blending functions: level r of the recursion (r = order for
// the functions the curve uses), or the Bernstein functions of a Bezier curve.
void draw_basis_panel(Figure& figure, const PlotCurve& c, int r, double top) {
  const double height = 230.0;
  std::vector<std::vector<glm::dvec2>> functions;
  std::vector<LegendEntry> legend;
  double u0 = 0.0, u1 = 1.0, a = 0.0, b = 1.0;
  std::string title;
  constexpr int kPerSpan = 48;
  if (c.knots) {
    const auto& kv = *c.knots;
    u0 = kv[0];
    u1 = kv[kv.size() - 1];
    std::tie(a, b) = kv.domain();
    const int count = kv.size() - r;
    functions.resize(count);
    for (int j = 0; j + 1 < kv.size(); ++j) {
      if (!(kv[j] < kv[j + 1])) continue;
      for (int s = 0; s <= kPerSpan; ++s) {
        // The last sample of a span is its left limit, so pieces meet where
        // the functions are continuous.
        double u = kv[j] + (kv[j + 1] - kv[j]) * s / kPerSpan;
        if (s == kPerSpan) u = std::nextafter(kv[j + 1], kv[j]);
        const auto levels = curves::cox_de_boor(kv, u);
        for (int k = 0; k < count; ++k) functions[k].push_back({u, levels[r - 1][k]});
      }
    }
    title = "B-spline blending functions of order " + std::to_string(r) + ", " + knot_summary(kv);
    for (int k = 0; k < count; ++k) {
      legend.push_back({"B", std::to_string(k) + "," + std::to_string(r), palette(k)});
    }
  } else {
    const int n = c.bezier_degree;
    functions.resize(n + 1);
    for (int s = 0; s <= 240; ++s) {
      const double u = s / 240.0;
      for (int k = 0; k <= n; ++k) functions[k].push_back({u, curves::bernstein(k, n, u)});
    }
    title = "Bezier blending functions of degree " + std::to_string(n);
    for (int k = 0; k <= n; ++k) {
      legend.push_back({"BEZ", std::to_string(k) + "," + std::to_string(n), palette(k)});
    }
  }
  const double pad = 0.02 * (u1 - u0);
  Frame frame{kLeft, top, kInner, height, u0 - pad, u1 + pad, -0.04, 1.08};
  if (c.knots) {  // shade the domain
    Path domain;
    domain.points = {frame.map({a, frame.y0}), frame.map({b, frame.y0}), frame.map({b, frame.y1}),
                     frame.map({a, frame.y1})};
    domain.closed = true;
    domain.fill = Color{0.93, 0.95, 1.0};
    figure.items.push_back(domain);
  }
  draw_axes(figure, frame, "u", "", c.name + ": " + title);
  if (c.knots) {
    const auto& kv = *c.knots;
    for (int j = 0; j < kv.size(); ++j) {
      const glm::dvec2 p = frame.map({kv[j], 0.0});
      figure.items.push_back(
          line({{p.x, frame.top + frame.height - 9}, {p.x, frame.top + frame.height}}, kInk, 2.0));
    }
  }
  for (std::size_t k = 0; k < functions.size(); ++k) {
    std::vector<glm::dvec2> mapped;
    for (const auto& p : functions[k]) mapped.push_back(frame.map(p));
    figure.items.push_back(line(mapped, palette(k), 2.0));
  }
  if (legend.size() > 14) {
    legend.resize(13);
    legend.push_back({"...", {}, kMuted, LegendEntry::Kind::dashed});
  }
  draw_legend(figure, frame, legend);
}

}  // namespace

template <glm::length_t N>
PlotCurve plot_curve(const curves::BezierCurve<N>& curve, std::string name, PlotAxes axes,
                     double tolerance) {
  PlotCurve plot;
  plot.name = std::move(name);
  if (tolerance <= 0.0) tolerance = default_tolerance<N>(curve.points());
  plot.polyline = sampled(curve, axes, tolerance);
  for (const auto& p : curve.points()) plot.points.push_back(pick<N>(p, axes));
  plot.bezier_degree = curve.degree();
  plot.start = xyz<N>(curve.derivatives(0.0, 2));
  plot.end = xyz<N>(curve.derivatives(1.0, 2));
  return plot;
}

template <glm::length_t N>
PlotCurve plot_curve(const curves::BSplineCurve<N>& curve, std::string name, PlotAxes axes,
                     double tolerance) {
  PlotCurve plot;
  plot.name = std::move(name);
  if (tolerance <= 0.0) tolerance = default_tolerance<N>(curve.points());
  plot.polyline = sampled(curve, axes, tolerance);
  for (const auto& p : curve.points()) plot.points.push_back(pick<N>(p, axes));
  const auto [start, end] = curve.domain();
  const auto& kv = curve.knots();
  for (int j = 0; j < kv.size(); ++j) {
    if (kv[j] < start || kv[j] > end || (j > 0 && kv[j] == kv[j - 1])) continue;
    plot.knot_points.push_back(pick<N>(curve.evaluate(kv[j]), axes));
  }
  plot.knots = kv;
  for (const auto& joint : curves::knot_joints(curve))
    plot.joints.push_back({pick<N>(joint.point, axes), joint.continuity});
  plot.start = xyz<N>(curve.derivatives(start, 2));
  plot.end = xyz<N>(curve.derivatives(end, 2));
  return plot;
}

template PlotCurve plot_curve(const curves::BezierCurve<2>&, std::string, PlotAxes, double);
template PlotCurve plot_curve(const curves::BezierCurve<3>&, std::string, PlotAxes, double);
template PlotCurve plot_curve(const curves::BSplineCurve<2>&, std::string, PlotAxes, double);
template PlotCurve plot_curve(const curves::BSplineCurve<3>&, std::string, PlotAxes, double);

namespace {

// The iso-parameter lines at `lines` + 1 even steps over [u0, u1] x [v0, v1].
template <class Surface>
void add_iso_lines(PlotCurve& plot, const Surface& surface, std::pair<double, double> u,
                   std::pair<double, double> v, PlotAxes axes, int lines) {
  lines = std::max(lines, 1);
  for (int k = 0; k <= lines; ++k) {
    const double t = static_cast<double>(k) / lines;
    for (const auto& iso : {surface.iso_u(u.first + t * (u.second - u.first)),
                            surface.iso_v(v.first + t * (v.second - v.first))}) {
      plot.extra_polylines.push_back(sampled(iso, axes, default_tolerance<3>(iso.points())));
    }
  }
}

}  // namespace

void add_iso_lines(PlotCurve& plot, const curves::BezierPatch& patch, PlotAxes axes, int lines) {
  add_iso_lines(plot, patch, {0.0, 1.0}, {0.0, 1.0}, axes, lines);
}

void add_iso_lines(PlotCurve& plot, const curves::BSplineSurface& surface, PlotAxes axes,
                   int lines) {
  add_iso_lines(plot, surface, surface.domain_u(), surface.domain_v(), axes, lines);
}

Figure plot_curves(std::span<const PlotCurve> curves, const PlotOptions& options) {
  Figure figure;
  figure.width = kLeft + kInner + kLegend;
  double top = kTitle;
  if (!curves.empty()) top = draw_curve_panel(figure, curves, options, top) + kBottom + 8;
  if (options.basis) {
    for (const auto& c : curves) {
      const int order = c.knots ? c.knots->order() : 1;
      const int first = (c.knots && options.levels) ? 1 : order;
      for (int r = first; r <= order; ++r) {
        if (!c.knots && r != order) continue;
        draw_basis_panel(figure, c, r, top + kTitle);
        top += kTitle + 230.0 + kBottom + 8;
      }
    }
  }
  figure.height = top;
  return figure;
}

}  // namespace sightline::visibility
