// Private to src/plot: the drawing primitives of one page, in inches, over a cairo context.
#pragma once
#include <string>

#include <cairo.h>

namespace dynalist::plot {

struct Rgb { double r, g, b; };

class Canvas {
 public:
  // `cr` is already scaled so that one user unit is one inch.
  // Text is laid out with unhinted metrics, so a PNG page places every label where the PDF does.
  explicit Canvas(cairo_t* cr);
  cairo_t* cr() const { return cr_; }

  void fill_background(double w, double h, Rgb c);
  void pen(Rgb c, double width_in, double dash_in = 0);  // dash 0 = solid
  void line(double x0, double y0, double x1, double y1);
  // Many lines of one pen: segment() adds each to the path, stroke() draws them all at once.
  void segment(double x0, double y0, double x1, double y1);
  void stroke() { cairo_stroke(cr_); }
  void rect(double x, double y, double w, double h);
  void clip_to(double x, double y, double w, double h);
  void save() { cairo_save(cr_); }
  void restore() { cairo_restore(cr_); }

  // Text with an optional "^exponent" drawn as a superscript. Anchors: ax 0 left, 0.5 centre,
  // 1 right; ay 0 baseline, 0.5 middle of capitals, 1 top of capitals.
  double text_width(const std::string& s, double size_in, bool bold = false);
  void text(double x, double y, const std::string& s, double size_in, double ax, double ay,
            bool bold = false, double angle_rad = 0);

 private:
  void font(double size_in, bool bold);
  cairo_t* cr_;
};

}  // namespace dynalist::plot
