#include "visibility/figure_png.h"

#include <cairo.h>

#include <cmath>
#include <memory>

#include "core/atomic_write.h"
#include "core/input_error.h"

namespace sightline::visibility {

namespace {

void set_color(cairo_t* cr, const Color& c, double alpha) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void stroke_and_fill(cairo_t* cr, const std::optional<Stroke>& stroke,
                     const std::optional<Color>& fill, double fill_opacity) {
  if (fill) {
    set_color(cr, *fill, fill_opacity);
    stroke ? cairo_fill_preserve(cr) : cairo_fill(cr);
  }
  if (stroke) {
    set_color(cr, stroke->color, stroke->opacity);
    cairo_set_line_width(cr, stroke->width);
    cairo_set_dash(cr, stroke->dash.empty() ? nullptr : stroke->dash.data(),
                   static_cast<int>(stroke->dash.size()), 0.0);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void draw(cairo_t* cr, const Path& path) {
  if (path.points.empty()) return;
  cairo_move_to(cr, path.points[0].x, path.points[0].y);
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    cairo_line_to(cr, path.points[i].x, path.points[i].y);
  }
  if (path.closed) cairo_close_path(cr);
  stroke_and_fill(cr, path.stroke, path.fill, path.fill_opacity);
}

void draw(cairo_t* cr, const Circle& circle) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, circle.center.x, circle.center.y, circle.radius, 0.0, 2.0 * M_PI);
  stroke_and_fill(cr, circle.stroke, circle.fill, 1.0);
}

double text_advance(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

void draw(cairo_t* cr, const Label& label) {
  const auto slant = label.italic ? CAIRO_FONT_SLANT_ITALIC : CAIRO_FONT_SLANT_NORMAL;
  cairo_save(cr);
  cairo_translate(cr, label.position.x, label.position.y);
  cairo_rotate(cr, -label.rotation * M_PI / 180.0);
  cairo_select_font_face(cr, "DejaVu Sans", slant, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, label.size);
  const double main = text_advance(cr, label.text);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 0.72 * label.size);
  const double sub = label.subscript.empty() ? 0.0 : text_advance(cr, label.subscript);
  const double total = main + sub;
  const double x = label.anchor == Anchor::start    ? 0.0
                   : label.anchor == Anchor::middle ? -0.5 * total
                                                    : -total;
  set_color(cr, label.color, 1.0);
  cairo_select_font_face(cr, "DejaVu Sans", slant, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, label.size);
  cairo_move_to(cr, x, 0.0);
  cairo_show_text(cr, label.text.c_str());
  if (!label.subscript.empty()) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, 0.72 * label.size);
    cairo_move_to(cr, x + main, 0.3 * label.size);
    cairo_show_text(cr, label.subscript.c_str());
  }
  cairo_restore(cr);
}

}  // namespace

void write_png(const Figure& figure, const std::filesystem::path& path, double scale) {
  const int width = static_cast<int>(std::ceil(figure.width * scale));
  const int height = static_cast<int>(std::ceil(figure.height * scale));
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> context(cairo_create(surface.get()),
                                                             cairo_destroy);
  cairo_t* cr = context.get();
  cairo_scale(cr, scale, scale);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  set_color(cr, figure.background, 1.0);
  cairo_paint(cr);
  for (const auto& item : figure.items) {
    std::visit([&](const auto& value) { draw(cr, value); }, item);
  }
  cairo_surface_flush(surface.get());
  core::atomic_write(path, [&](const std::filesystem::path& temporary) {
    if (cairo_surface_write_to_png(surface.get(), temporary.c_str()) != CAIRO_STATUS_SUCCESS) {
      throw core::InputError(path.string() + ": cannot write the PNG image");
    }
  });
}

}  // namespace sightline::visibility
