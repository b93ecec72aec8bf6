// Where pages go: one multi-page PDF (cairo_pdf_surface) or one PNG per page (image surface).
#include <cairo-pdf.h>
#include <cairo.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "canvas.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/core/output_file.hpp"
#include "dynalist/plot/plots.hpp"

namespace dynalist::plot {
namespace {

namespace fs = std::filesystem;
constexpr double kPdfPointsPerInch = 72.0;
constexpr const char* kPathRule = "plot path must end in .pdf (one PDF) or '/' (a folder of PNGs)";
constexpr const char* kFixedCreationDate = "1976-01-01T00:00:00Z";  // the year of DYNALIST II

std::string cairo_reason(cairo_status_t st) { return cairo_status_to_string(st); }

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The PDF streams into a core::OutputFile: the previous PDF is replaced only when the new one is
// complete (close()); a run that fails or is killed leaves it as it was.
class PdfSink final : public PlotSink {
 public:
  explicit PdfSink(const std::string& path) : PlotSink(path), out_(std::make_unique<core::OutputFile>(path)) {
    // The first page's size is set again per page; 11 x 14.2 in until then.
    surface_ = cairo_pdf_surface_create_for_stream(&PdfSink::write_bytes, this, page_width_in(11.0) * kPdfPointsPerInch,
                                                   11.0 * kPdfPointsPerInch);
    const cairo_status_t st = cairo_surface_status(surface_);
    if (st != CAIRO_STATUS_SUCCESS) {
      cairo_surface_destroy(surface_);
      surface_ = nullptr;
      throw DataFileError(path, "cannot write plots: " + cairo_reason(st));
    }
    cairo_pdf_surface_restrict_to_version(surface_, CAIRO_PDF_VERSION_1_4);  // 1.4: no object streams, pages stay countable
    // cairo stamps the current time as /CreationDate; a fixed date keeps the same deck giving a
    // byte-identical PDF (cairo 1.16 writes no other time or random ID).
    cairo_pdf_surface_set_metadata(surface_, CAIRO_PDF_METADATA_CREATE_DATE, kFixedCreationDate);
  }
  ~PdfSink() override {
    // Not closed (the run stopped): the surface is dropped and the temporary with it.
    out_.reset();
    if (surface_) cairo_surface_destroy(surface_);
  }

 private:
  static cairo_status_t write_bytes(void* closure, const unsigned char* data, unsigned int length) {
    auto* self = static_cast<PdfSink*>(closure);
    if (!self->out_ || !self->write_error_.empty()) return CAIRO_STATUS_WRITE_ERROR;
    try {
      self->out_->write(data, length);
    } catch (const DataFileError& e) {
      self->write_error_ = e.what();
      return CAIRO_STATUS_WRITE_ERROR;
    }
    return CAIRO_STATUS_SUCCESS;
  }
  void draw_page(const std::string& /*stem*/, double w, double h,
                 const std::function<void(Canvas&)>& draw) override {
    cairo_pdf_surface_set_size(surface_, w * kPdfPointsPerInch, h * kPdfPointsPerInch);
    cairo_t* cr = cairo_create(surface_);
    cairo_scale(cr, kPdfPointsPerInch, kPdfPointsPerInch);
    Canvas canvas(cr);
    try {
      draw(canvas);
    } catch (...) {
      cairo_destroy(cr);
      throw;
    }
    cairo_show_page(cr);
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (!write_error_.empty()) throw DataFileError(path_, write_error_);
    if (st != CAIRO_STATUS_SUCCESS) throw DataFileError(path_, "cannot draw plot: " + cairo_reason(st));
    if (files_.empty()) files_.push_back(path_);
  }
  void finish() override {
    cairo_surface_finish(surface_);
    const cairo_status_t st = cairo_surface_status(surface_);
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    if (!write_error_.empty()) throw DataFileError(path_, write_error_);
    if (st != CAIRO_STATUS_SUCCESS) throw DataFileError(path_, "cannot write plots: " + cairo_reason(st));
    if (plots_ > 0) out_->commit();  // no plot was requested: no empty PDF, the previous one stays
    out_.reset();
  }
  std::unique_ptr<core::OutputFile> out_;
  std::string write_error_;  // the first failed write's message (cairo only sees a status)
  cairo_surface_t* surface_ = nullptr;
};

// One page drawn onto a new RGB image surface at kPngPixelsPerInch (drawing units are inches).
// The caller owns the surface; `status` is the drawing's cairo status.
cairo_surface_t* draw_image(double w, double h, const std::function<void(Canvas&)>& draw, cairo_status_t& status) {
  const int wp = static_cast<int>(std::lround(w * kPngPixelsPerInch));
  const int hp = static_cast<int>(std::lround(h * kPngPixelsPerInch));
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, wp, hp);
  cairo_t* cr = cairo_create(surface);
  cairo_scale(cr, kPngPixelsPerInch, kPngPixelsPerInch);
  Canvas canvas(cr);
  try {
    draw(canvas);
  } catch (...) {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    throw;
  }
  status = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  return surface;
}

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

class PngSink final : public PlotSink {
 public:
  explicit PngSink(const std::string& dir) : PlotSink(dir) {}

 private:
  void draw_page(const std::string& stem, double w, double h,
                 const std::function<void(Canvas&)>& draw) override {
    const std::string file = (fs::path(path_) / (stem + ".png")).string();
    cairo_status_t st = CAIRO_STATUS_SUCCESS;
    cairo_surface_t* surface = draw_image(w, h, draw, st);
    std::string png;
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png_stream(surface, &append_bytes, &png);
    cairo_surface_destroy(surface);
    if (st != CAIRO_STATUS_SUCCESS) throw DataFileError(file, "cannot write plot: " + cairo_reason(st));
    core::write_output_file(file, png);  // whole or not at all
    files_.push_back(file);
  }
  void finish() override {}
};

class RasterSink final : public PlotSink {
 public:
  explicit RasterSink(std::vector<Raster>& out) : PlotSink("(memory)"), out_(out) {}

 private:
  void draw_page(const std::string& stem, double w, double h,
                 const std::function<void(Canvas&)>& draw) override {
    Raster r;
    r.stem = stem;
    cairo_status_t st = CAIRO_STATUS_SUCCESS;
    cairo_surface_t* surface = draw_image(w, h, draw, st);
    r.width = cairo_image_surface_get_width(surface);
    r.height = cairo_image_surface_get_height(surface);
    if (st == CAIRO_STATUS_SUCCESS) {
      const unsigned char* data = cairo_image_surface_get_data(surface);
      const int stride = cairo_image_surface_get_stride(surface);
      r.pixels.resize(static_cast<std::size_t>(r.width) * static_cast<std::size_t>(r.height));
      for (int y = 0; y < r.height; ++y) {
        const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
        for (int x = 0; x < r.width; ++x)
          r.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(r.width) + static_cast<std::size_t>(x)] =
              row[x] & 0xFFFFFFu;
      }
    }
    cairo_surface_destroy(surface);
    if (st != CAIRO_STATUS_SUCCESS) throw DataFileError(path_, "cannot draw plot: " + cairo_reason(st));
    out_.push_back(std::move(r));
  }
  void finish() override {}
  std::vector<Raster>& out_;
};

}  // namespace

std::unique_ptr<PlotSink> open_raster_sink(std::vector<Raster>& out) {
  return std::unique_ptr<PlotSink>(new RasterSink(out));
}

PlotTarget plot_target(const std::string& path) {
  std::error_code ec;
  if (path.empty()) return PlotTarget::invalid;
  if (ends_with(path, "/") || fs::is_directory(path, ec)) return PlotTarget::png_folder;
  std::string lower = path;
  for (auto& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ends_with(lower, ".pdf") ? PlotTarget::pdf : PlotTarget::invalid;
}

void check_plot_path(const std::string& path) {
  switch (plot_target(path)) {
    case PlotTarget::invalid: throw DataFileError(path, path.empty() ? "no plot file named" : kPathRule);
    case PlotTarget::pdf: core::check_output_path(path); return;
    case PlotTarget::png_folder: break;
  }
  bool exists = false;
  const int err = core::output_folder_error(path, exists);
  if (err == 0) return;
  if (exists) throw DataFileError(path, std::string("cannot write plots: ") + std::strerror(err));
  throw DataFileError(path, std::string("cannot create the plot folder: ") + std::strerror(err));
}

std::unique_ptr<PlotSink> PlotSink::open(const std::string& path) {
  std::error_code ec;
  switch (plot_target(path)) {
    case PlotTarget::invalid: throw DataFileError(path, path.empty() ? "no plot file named" : kPathRule);
    case PlotTarget::pdf: return std::unique_ptr<PlotSink>(new PdfSink(path));
    case PlotTarget::png_folder: break;
  }
  fs::create_directories(path, ec);
  if (!fs::is_directory(path, ec))
    throw DataFileError(path, "cannot create the plot folder" + (ec ? ": " + ec.message() : std::string()));
  return std::unique_ptr<PlotSink>(new PngSink(path));
}

PlotSink::~PlotSink() = default;

std::vector<std::string> PlotSink::files() const { return files_; }

void PlotSink::page(const std::string& stem, double width_in, double height_in,
                    const std::function<void(Canvas&)>& draw) {
  if (closed_) throw DataFileError(path_, "plot output already closed");
  if (!(width_in > 0) || !(height_in > 0)) throw DataFileError(path_, "plot page has no size");
  draw_page(stem, width_in, height_in, draw);
  ++plots_;
}

void PlotSink::close() {
  if (closed_) return;
  closed_ = true;
  finish();
}

}  // namespace dynalist::plot
