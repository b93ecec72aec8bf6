// Private to src/plot: the two font faces every plot uses (DejaVu Sans and DejaVu Sans Bold).
#pragma once
#include <cairo.h>

namespace dynalist::plot {

// Loaded once per process straight from Debian's fonts-dejavu-core files through FreeType, so
// drawing never starts a fontconfig scan (most of a small deck's plotting time went there).
// Where those files are missing, cairo's own "DejaVu Sans" lookup (fontconfig) is used instead.
// The faces live until the process ends; cairo serialises its use of them.
cairo_font_face_t* plot_font(bool bold);

}  // namespace dynalist::plot
