// Drawing primitives over cairo (inches); superscripts for "10^-3" labels.
#include "canvas.hpp"

#include "dynalist/core/utf8.hpp"
#include "fonts.hpp"

namespace dynalist::plot {
namespace {

constexpr double kSupScale = 0.7;   // superscript size relative to the base text
constexpr double kSupRaise = 0.45;  // raise, in base text sizes
constexpr double kCapHeight = 0.72; // DejaVu Sans capital height, in font sizes

struct Split { std::string base, sup; };
// cairo refuses text that is not UTF-8 (a deck's Latin-1 title): invalid bytes are drawn as U+FFFD.
Split split_exponent(const std::string& text) {
  const std::string s = core::valid_utf8(text);
  const auto p = s.find('^');
  if (p == std::string::npos) return {s, {}};
  return {s.substr(0, p), s.substr(p + 1)};
}

}  // namespace

Canvas::Canvas(cairo_t* cr) : cr_(cr) {
  cairo_font_options_t* opts = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(opts, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(opts, CAIRO_HINT_STYLE_SLIGHT);  // Debian's fontconfig default
  cairo_set_font_options(cr_, opts);
  cairo_font_options_destroy(opts);
}

void Canvas::fill_background(double w, double h, Rgb c) {
  cairo_set_source_rgb(cr_, c.r, c.g, c.b);
  cairo_rectangle(cr_, 0, 0, w, h);
  cairo_fill(cr_);
}

void Canvas::pen(Rgb c, double width_in, double dash_in) {
  cairo_set_source_rgb(cr_, c.r, c.g, c.b);
  cairo_set_line_width(cr_, width_in);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, dash_in > 0 ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
  if (dash_in > 0) {
    const double d[2] = {dash_in, 0.6 * dash_in};
    cairo_set_dash(cr_, d, 2, 0);
  } else {
    cairo_set_dash(cr_, nullptr, 0, 0);
  }
}

void Canvas::line(double x0, double y0, double x1, double y1) {
  segment(x0, y0, x1, y1);
  cairo_stroke(cr_);
}

void Canvas::segment(double x0, double y0, double x1, double y1) {
  cairo_move_to(cr_, x0, y0);
  cairo_line_to(cr_, x1, y1);
}

void Canvas::rect(double x, double y, double w, double h) {
  cairo_rectangle(cr_, x, y, w, h);
  cairo_stroke(cr_);
}

void Canvas::clip_to(double x, double y, double w, double h) {
  cairo_rectangle(cr_, x, y, w, h);
  cairo_clip(cr_);
}

void Canvas::font(double size_in, bool bold) {
  cairo_set_font_face(cr_, plot_font(bold));
  cairo_set_font_size(cr_, size_in);
}

double Canvas::text_width(const std::string& s, double size_in, bool bold) {
  const Split parts = split_exponent(s);
  cairo_text_extents_t e;
  font(size_in, bold);
  cairo_text_extents(cr_, parts.base.c_str(), &e);
  double w = e.x_advance;
  if (!parts.sup.empty()) {
    font(size_in * kSupScale, bold);
    cairo_text_extents(cr_, parts.sup.c_str(), &e);
    w += e.x_advance + 0.05 * size_in;
  }
  return w;
}

void Canvas::text(double x, double y, const std::string& s, double size_in, double ax, double ay,
                  bool bold, double angle_rad) {
  const Split parts = split_exponent(s);
  const double w = text_width(s, size_in, bold);
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  if (angle_rad != 0) cairo_rotate(cr_, angle_rad);
  const double x0 = -ax * w;
  const double y0 = ay * kCapHeight * size_in;
  font(size_in, bold);
  cairo_move_to(cr_, x0, y0);
  cairo_show_text(cr_, parts.base.c_str());
  if (!parts.sup.empty()) {
    double cx = 0, cy = 0;
    cairo_get_current_point(cr_, &cx, &cy);
    font(size_in * kSupScale, bold);
    cairo_move_to(cr_, cx + 0.05 * size_in, y0 - kSupRaise * size_in);
    cairo_show_text(cr_, parts.sup.c_str());
  }
  cairo_restore(cr_);
}

}  // namespace dynalist::plot
