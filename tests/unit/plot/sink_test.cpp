#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "dynalist/core/error.hpp"
#include "dynalist/plot/plots.hpp"
#include "unit/plot/oscillator.hpp"

namespace dynalist::plot {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  fs::path p = fs::temp_directory_path() / ("dynalist_plot_" + std::string(info->name()) + "_" + name);
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// "/Type /Page" objects, not the "/Type /Pages" tree.
int pdf_pages(const std::string& pdf) {
  int n = 0;
  for (auto pos = pdf.find("/Type /Page"); pos != std::string::npos; pos = pdf.find("/Type /Page", pos + 1))
    if (pos + 11 >= pdf.size() || pdf[pos + 11] != 's') ++n;
  return n;
}

struct PngSize { unsigned w = 0, h = 0; };
PngSize png_size(const std::string& png) {
  static const std::string sig("\x89PNG\r\n\x1a\n", 8);
  EXPECT_EQ(png.substr(0, 8), sig);
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + static_cast<std::size_t>(i)]);
    return v;
  };
  return {be32(16), be32(20)};
}

PlotJob job_for(std::vector<int> look, std::vector<int> nplot, double size) {
  PlotJob j;
  j.title = "SAMPLE PROBLEM 1 - TRAIN ON TRACK";
  j.case_label = "case 5 (Segment 4)";
  j.case_number = 5;
  j.size_in = size;
  j.look = std::move(look);
  j.nplot = std::move(nplot);
  return j;
}

TEST(PdfSink, OnePagePerPlot) {
  const auto path = scratch("plots.pdf");
  const auto r = testing::oscillator_result({9, 10, 19});
  auto sink = PlotSink::open(path.string());
  EXPECT_EQ(render_response(r, job_for({10, 11, 20}, {1, 0, 1}, 10.0), *sink), 8);
  auto job2 = job_for({10}, {1}, 10.0);
  job2.case_number = 6;
  job2.kind = 2;
  EXPECT_EQ(render_response(r, job2, *sink), 4);
  sink->close();
  EXPECT_EQ(sink->plots(), 12);
  ASSERT_EQ(sink->files(), std::vector<std::string>{path.string()});
  const std::string pdf = slurp(path);
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_EQ(pdf_pages(pdf), 12);
  // Page size 10 in high, 10*11/8.5 = 12.941 in wide, in points.
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 931.76"), std::string::npos);
  EXPECT_EQ(pdf.find("/MediaBox [ 0 0 720 "), std::string::npos);  // never portrait
  fs::remove(path);
}

TEST(PdfSink, NothingRequestedLeavesNoFile) {
  const auto path = scratch("none.pdf");
  const auto r = testing::oscillator_result({9});
  auto sink = PlotSink::open(path.string());
  EXPECT_EQ(render_response(r, job_for({10}, {0}, 11.0), *sink), 0);
  sink->close();
  EXPECT_EQ(sink->plots(), 0);
  EXPECT_TRUE(sink->files().empty());
  EXPECT_FALSE(fs::exists(path));
}

TEST(PngSink, OneFilePerPlotSizedBySize) {
  for (double size : {10.0, 8.0}) {
    const auto dir = scratch("png" + std::to_string(static_cast<int>(size)) + "/");
    const auto r = testing::oscillator_result({9, 19});
    auto sink = PlotSink::open(dir.string());
    EXPECT_EQ(render_response(r, job_for({10, 20}, {1, 1}, size), *sink), 8);
    sink->close();
    ASSERT_EQ(sink->files().size(), 8u);
    EXPECT_EQ(fs::path(sink->files()[0]).filename(), "case05_u010_freq.png");
    EXPECT_EQ(fs::path(sink->files()[1]).filename(), "case05_u010_psd.png");
    EXPECT_EQ(fs::path(sink->files()[2]).filename(), "case05_u010_sine.png");
    EXPECT_EQ(fs::path(sink->files()[3]).filename(), "case05_u010_periodic.png");
    EXPECT_EQ(fs::path(sink->files()[7]).filename(), "case05_u020_periodic.png");
    for (const auto& f : sink->files()) {
      const auto sz = png_size(slurp(f));
      EXPECT_EQ(sz.h, static_cast<unsigned>(std::lround(size * 100)));
      EXPECT_EQ(sz.w, static_cast<unsigned>(std::lround(size * 11.0 / 8.5 * 100)));
    }
    fs::remove_all(dir);
  }
}

TEST(PngSink, ExistingFolderWithoutSlash) {
  const auto dir = scratch("folder");
  fs::create_directories(dir);
  auto sink = PlotSink::open(dir.string());
  const auto r = testing::oscillator_result({0});
  EXPECT_EQ(render_response(r, job_for({1}, {1}, 4.0), *sink), 4);
  EXPECT_TRUE(fs::exists(dir / "case05_u001_freq.png"));
  fs::remove_all(dir);
}

TEST(PlotSinkOpen, UnwritableOrUnknownPathThrowsDataFileError) {
  EXPECT_THROW(PlotSink::open("/nonexistent-dir-dynalist/x.pdf"), DataFileError);
  try {
    PlotSink::open("plots.txt");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "plots.txt");
  }
  const auto file = scratch("afile");
  std::ofstream(file) << "x";
  EXPECT_THROW(PlotSink::open(file.string() + "/"), DataFileError);  // a file is in the way
  fs::remove(file);
}

TEST(Render, OnlyCurvesPresentAreDrawn) {
  auto r = testing::oscillator_result({9});
  r.psd.clear();
  r.sine.clear();
  r.periodic.clear();
  const auto path = scratch("freq_only.pdf");
  auto sink = PlotSink::open(path.string());
  EXPECT_EQ(render_response(r, job_for({10}, {1}, 11.0), *sink), 1);
  sink->close();
  EXPECT_EQ(pdf_pages(slurp(path)), 1);
  fs::remove(path);
}

}  // namespace
}  // namespace dynalist::plot
