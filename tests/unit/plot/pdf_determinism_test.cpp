// The same plots give a byte-identical PDF whenever they are drawn: cairo's /CreationDate (the
// only time stamp it writes) is fixed by the sink.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "dynalist/plot/plots.hpp"
#include "unit/plot/oscillator.hpp"

namespace dynalist::plot {
namespace {

namespace fs = std::filesystem;

std::string draw_pdf(const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("dynalist_pdf_determinism_" + name + ".pdf");
  fs::remove(path);
  PlotJob job;
  job.title = "DETERMINISM";
  job.case_label = "case 1 (Segment 4)";
  job.case_number = 1;
  job.look = {1, 2};
  job.nplot = {1, 1};
  const auto result = testing::oscillator_result({0, 1});
  auto sink = PlotSink::open(path.string());
  EXPECT_GT(render_response(result, job, *sink), 0);
  sink->close();
  std::ifstream in(path, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), {}};
  fs::remove(path);
  return bytes;
}

TEST(PdfDeterminism, SamePlotsSecondsApartGiveIdenticalBytes) {
  const std::string first = draw_pdf("a");
  // The creation date has one-second resolution: without the fixed date the two would differ.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  const std::string second = draw_pdf("b");
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.substr(0, 5), "%PDF-");
  EXPECT_TRUE(first == second) << "PDF bytes differ between two runs";
  EXPECT_NE(first.find("/CreationDate (19760101000000Z)"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::plot
