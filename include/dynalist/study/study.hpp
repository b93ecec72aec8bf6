// A parameter study in a folder: each grid point's critical speed (a speed sweep of the deck with
// the point's parameter values), written atomically to DIR/points/ as it is solved, so that a rerun
// or another worker skips points already done; results.csv and results.json are assembled from
// those files alone, so a local run and a scheduler's chunks give the same bytes.
#pragma once
#include <complex>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/progress.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/solve/sweep.hpp"
#include "dynalist/study/parameters.hpp"
#include "dynalist/study/plan.hpp"

namespace dynalist::study {

struct SensitivityRow {
  std::string parameter;
  double value = 0;
  double d_re = 0, d_im = 0;  // d lambda / d p
  double relative = 0;        // d Re(lambda)/dp * p
};

// How a point's deck is solved (the sweep's in-memory Segments 1-3, supplied by the caller).
struct PointEngine {
  // The system modes of `cases` at velocity v.
  std::function<solve::SweepSample(const std::vector<deck::Case>& cases, double v)> sample;
  // Sensitivities of system mode `column` at velocity v, largest first.
  std::function<std::vector<SensitivityRow>(const std::vector<deck::Case>& cases, double v, int column)> sensitivities;
  // The response RMS of each of `look` (1-based system u-coordinates) at velocity v, from the
  // deck's Segment 4 case (asked for only when the plan has look coordinates).
  std::function<std::vector<double>(const std::vector<deck::Case>& cases, double v, const std::vector<int>& look)>
      response_rms;
};

struct PointResult {
  std::size_t index = 0;
  std::vector<double> values;  // one per axis
  std::string kind;            // "critical", "stable", "unstable" (unstable at every speed)
  double critical_speed = 0;   // kind critical
  double bracket_lo = 0, bracket_hi = 0;
  int mode = 0;                // 1-based tracked mode (critical, unstable)
  std::complex<double> eigenvalue{0, 0};
  double frequency_hz = 0, damping_ratio = 0;
  std::vector<SensitivityRow> sensitivities;
  std::vector<double> rms;  // one per plan look coordinate, at the plan's at_speed
};

class Study {
 public:
  // Parses the plan's deck and resolves every axis name (InputError when a name is unknown).
  Study(Plan plan, std::string folder);

  const Plan& plan() const { return plan_; }
  const deck::Deck& deck() const { return deck_; }
  const std::string& folder() const { return folder_; }
  // The deck parameters each axis sets.
  const std::vector<std::vector<Parameter>>& targets() const { return targets_; }

  // The deck cases with point `index`'s values applied.
  std::vector<deck::Case> cases_at(std::size_t index) const;
  // Solves one point (the sweep on one thread).
  PointResult solve(std::size_t index, const PointEngine& engine) const;

  std::string point_path(std::size_t index) const;  // DIR/points/000042.json
  void write_point(const PointResult& r) const;      // atomically
  // The point's file when it exists and belongs to this plan and point; nothing otherwise.
  std::optional<PointResult> read_point(std::size_t index) const;

  // Solves every point of [first, last) without a verified file on `threads` workers, writing
  // each one as it finishes; progress as "study point" done of (last - first). Returns the number
  // solved. The first failure (lowest point) is rethrown after the others have finished.
  std::size_t run(std::size_t first, std::size_t last, int threads, const PointEngine& engine,
                  core::Progress& progress = core::no_progress()) const;

  // Every point's result from its file. Throws DataFileError naming the first point missing.
  std::vector<PointResult> collect() const;

  void write_plan() const;  // DIR/plan.json

 private:
  Plan plan_;
  std::string folder_;
  deck::Deck deck_;
  std::vector<std::vector<Parameter>> targets_;
};

// The results column of look coordinate u: "rms_u10".
std::string rms_column(int u);

// DIR/results.csv: the axis names, then critical_speed,kind,mode,frequency_hz,damping_ratio, then
// one rms_uN column per look coordinate; one row per point in grid order. Empty cells where a
// column has no value (no critical speed).
std::string results_csv(const Plan& plan, const std::vector<PointResult>& points);
// DIR/results.json: the plan, every row with its sensitivities (and its rms_uN values), and the
// plot files. `rms_of` says which RMS the look columns hold ("psd", "periodic"; "" without look).
std::string results_json(const Plan& plan, const std::string& title, const std::vector<PointResult>& points,
                         const std::vector<std::string>& plots, const std::string& rms_of = "");

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s);

}  // namespace dynalist::study
