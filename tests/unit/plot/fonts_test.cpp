// The plot fonts come from DejaVu's files through FreeType, not from a fontconfig lookup.
#include <gtest/gtest.h>

#include <filesystem>

#include "../../../src/plot/fonts.hpp"
#include "unit/plot/oscillator.hpp"

namespace dynalist::plot {
namespace {

namespace fs = std::filesystem;

bool dejavu_installed() {
  return fs::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf") &&
         fs::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf");
}

TEST(PlotFonts, FacesAreLoadedOnceFromTheDejaVuFiles) {
  if (!dejavu_installed()) GTEST_SKIP() << "fonts-dejavu-core is not installed";
  cairo_font_face_t* regular = plot_font(false);
  cairo_font_face_t* bold = plot_font(true);
  ASSERT_EQ(cairo_font_face_status(regular), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_font_face_status(bold), CAIRO_STATUS_SUCCESS);
  EXPECT_NE(regular, bold);
  // FreeType faces, not cairo's "toy" faces that fontconfig resolves at first use.
  EXPECT_EQ(cairo_font_face_get_type(regular), CAIRO_FONT_TYPE_FT);
  EXPECT_EQ(cairo_font_face_get_type(bold), CAIRO_FONT_TYPE_FT);
  EXPECT_EQ(plot_font(false), regular);
  EXPECT_EQ(plot_font(true), bold);
}

TEST(PlotFonts, PdfEmbedsBothDejaVuFaces) {
  if (!dejavu_installed()) GTEST_SKIP() << "fonts-dejavu-core is not installed";
  const std::string pdf = testing::oscillator_pdf("FONTS", "plot_fonts");
  ASSERT_FALSE(pdf.empty());
  EXPECT_NE(pdf.find("+DejaVuSans\n"), std::string::npos) << "regular face not embedded";
  EXPECT_NE(pdf.find("+DejaVuSans-Bold\n"), std::string::npos) << "bold face not embedded";
}

}  // namespace
}  // namespace dynalist::plot
