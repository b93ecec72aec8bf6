// Plotted output of Segment 4 (manual Sections 4.4 and A.4): one page per plot, drawn with
// cairo into a multi-page PDF or one PNG per plot. cairo never appears in this header.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "dynalist/plot/axes.hpp"
#include "dynalist/solve/response.hpp"

namespace dynalist::plot {

// A fixed vertical scale (FREQSC, SINESC, PSDSC, PERDSC). The manual: frequency, sine and PSD
// scales are automatic when either bound is zero; the periodic scale only when both are.
struct Scale {
  double lo = 0, hi = 0;
  bool fixed() const { return lo != 0 && hi != 0; }
  bool fixed_linear() const { return lo != 0 || hi != 0; }  // PERDSC rule
};

struct PlotJob {
  std::string title;       // deck title (card 1)
  std::string case_label;  // e.g. "case 5 (Segment 4)"
  int case_number = 0;     // 1-based; names the PNG files (case05_...)
  int kind = 0;            // 0 displacement, 1 velocity, 2 acceleration
  double size_in = 11.0;   // SIZE: plot height in inches; all dimensions scale with it
  std::vector<int> look;   // 1-based u-coordinates (LOOK), index j
  std::vector<int> nplot;  // 1 = plot LOOK(j)
  std::vector<Scale> freqsc, sinesc, psdsc, perdsc;  // per LOOK index j (may be shorter = automatic)
};

class Canvas;  // one page being drawn; defined inside src/plot (wraps cairo)

// What a --plots path names: one multi-page PDF (ends in .pdf, any case), a folder of PNGs (ends
// in '/' or is an existing folder), or neither (a usage error: "plot path must end in ...").
enum class PlotTarget { pdf, png_folder, invalid };
PlotTarget plot_target(const std::string& path);

// Before any plot is drawn: throws the DataFileError(path, reason) that opening the plots would
// meet (the PDF's temporary cannot be created beside it, the PNG folder or the folder it would be
// created in is not a writable folder). Leaves nothing behind and creates no folder.
void check_plot_path(const std::string& path);

// One multi-page PDF (path ends in .pdf) or one PNG per plot in a folder (path ends in '/' or is
// an existing folder; a missing folder ending in '/' is created). Throws
// dynalist::DataFileError(path, reason) when it cannot be written.
class PlotSink {
 public:
  static std::unique_ptr<PlotSink> open(const std::string& path);
  virtual ~PlotSink();
  PlotSink(const PlotSink&) = delete;
  PlotSink& operator=(const PlotSink&) = delete;

  int plots() const { return plots_; }                              // pages / files written so far
  std::vector<std::string> files() const;                           // the PDF once, or each PNG
  void close();  // finishes the PDF (a PDF with no page is removed); idempotent

  // Draws one page of width x height inches (drawing units are inches). `stem` names the PNG
  // file (stem + ".png"); the PDF ignores it.
  void page(const std::string& stem, double width_in, double height_in,
            const std::function<void(Canvas&)>& draw);

 protected:
  explicit PlotSink(std::string path) : path_(std::move(path)) {}
  virtual void draw_page(const std::string& stem, double width_in, double height_in,
                         const std::function<void(Canvas&)>& draw) = 0;
  virtual void finish() = 0;
  std::string path_;
  std::vector<std::string> files_;
  int plots_ = 0;
  bool closed_ = false;
};

enum class PlotType { frequency, psd, sine, periodic };

// What one page will show: computed before drawing so the ranges can be checked.
struct PlotPage {
  PlotType type = PlotType::frequency;
  int look_index = 0;      // j (0-based) in job.look
  int u = 0;               // 1-based u-coordinate
  std::string stem;        // "case05_u010_freq"
  AxisRange x, y;          // x: frequency (log) or time (linear); y: amplitude
  AxisRange phase;         // frequency plots only: phase lag in degrees (linear)
  AxisRange input;         // periodic plots only: the input waveform's panel (automatic)
  bool y_fixed = false;    // y comes from a fixed scale (curves are clipped to it)
  std::vector<std::string> notes;  // e.g. an unusable fixed scale that was ignored
};

// Every page render_response would draw, in order: per LOOK j with NPLOT(j)=1, the frequency
// response, PSD, sine and periodic plots for which the result holds a curve at LOOK(j).
// y is the response's range: FREQSC/PSDSC/SINESC/PERDSC when fixed, else automatic.
std::vector<PlotPage> plan_plots(const solve::ResponseResult& result, const PlotJob& job);

// Draws every requested plot of one Segment 4 case; returns how many were drawn.
int render_response(const solve::ResponseResult& result, const PlotJob& job, PlotSink& sink);

// Page size for SIZE (inches): height SIZE, width SIZE*11/8.5. PNG pixels = inches * 100.
inline constexpr double kPngPixelsPerInch = 100.0;
inline double page_width_in(double size_in) { return size_in * 11.0 / 8.5; }

// The region (inches from the top-left corner) holding every panel of a page: curves never
// leave it. Page furniture (title, headings, labels, notes) lies outside.
struct Box { double x = 0, y = 0, w = 0, h = 0; };
Box plot_area_in(double size_in);

// A page kept in memory as pixels (100 per inch, 0xRRGGBB row-major): for tests and embedding.
struct Raster {
  std::string stem;
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;
  std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)]; }
};
// A sink that appends each page to `out` (which must outlive it); files() stays empty.
std::unique_ptr<PlotSink> open_raster_sink(std::vector<Raster>& out);

}  // namespace dynalist::plot
