// DejaVu Sans from its files through FreeType, with fontconfig only as the fallback.
#include "fonts.hpp"

#include <array>
#include <string>

#include <cairo-ft.h>
#include <ft2build.h>
#include FT_FREETYPE_H

namespace dynalist::plot {
namespace {

// Where Debian (fonts-dejavu-core) and most other distributions put the two files.
constexpr std::array kFontFolders = {"/usr/share/fonts/truetype/dejavu/", "/usr/share/fonts/dejavu/",
                                     "/usr/share/fonts/TTF/"};

cairo_font_face_t* toy_face(bool bold) {
  return cairo_toy_font_face_create("DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                                    bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
}

cairo_font_face_t* file_face(FT_Library lib, const char* file) {
  for (const char* folder : kFontFolders) {
    FT_Face face = nullptr;
    if (FT_New_Face(lib, (std::string(folder) + file).c_str(), 0, &face) != 0) continue;
    cairo_font_face_t* cf = cairo_ft_font_face_create_for_ft_face(face, 0);
    if (cairo_font_face_status(cf) == CAIRO_STATUS_SUCCESS) return cf;
    cairo_font_face_destroy(cf);
    FT_Done_Face(face);
  }
  return nullptr;
}

struct Faces {
  FT_Library lib = nullptr;
  cairo_font_face_t* regular = nullptr;
  cairo_font_face_t* bold = nullptr;
  Faces() {
    if (FT_Init_FreeType(&lib) == 0) {
      regular = file_face(lib, "DejaVuSans.ttf");
      bold = file_face(lib, "DejaVuSans-Bold.ttf");
    }
    // Both from the files or both from fontconfig: never one of each.
    if (!regular || !bold) {
      regular = toy_face(false);
      bold = toy_face(true);
    }
  }
};

}  // namespace

cairo_font_face_t* plot_font(bool bold) {
  static const Faces faces;
  return bold ? faces.bold : faces.regular;
}

}  // namespace dynalist::plot
