// A parameter study's plan: the deck (its text, so every worker solves the same deck), the grid of
// varied parameters and the speed sweep run at each grid point. Written to DIR/plan.json so that
// any scheduler can run `dynalist study --task I DIR` for a chunk of points.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace dynalist::study {

// One axis of the grid: `count` values from lo to hi, both included, evenly or geometrically spaced.
struct Axis {
  std::string name;  // the parameter name exactly as given
  double lo = 0, hi = 0;
  int count = 1;
  bool log = false;
  std::vector<double> values() const;
};

// "NAME=LO:HI:N" or "NAME=LO:HI:N:log". Throws InputError at "--vary" when malformed.
Axis parse_axis(const std::string& text);

// The --look values, each a system u-coordinate number (1-based, as in SHAKE's LOOK) or a comma
// list of them ("10,11,20"), in the order given. Throws InputError at "--look" for a value that
// is not a positive whole number or a coordinate given twice.
std::vector<int> parse_look(const std::vector<std::string>& given);

struct Plan {
  std::string deck_name;  // as given on the command line (diagnostics cite it)
  std::string deck_text;
  std::vector<Axis> axes;
  double from = 0, to = 0;  // the sweep's speed range, resolved
  int steps = 50;
  double tolerance = 1e-6;
  bool sensitivities = true;
  // 0: the sweep solves the dense system at each speed; K > 0: the sparse system path, the K
  // rightmost modes (`--system-method sparse --least-damped K`).
  int least_damped = 0;
  // The response RMS of these system u-coordinates (1-based) at speed at_speed, from the deck's
  // Segment 4 case; none: no RMS columns.
  std::vector<int> look;
  double at_speed = 0;
  std::size_t chunk = 1;  // points per scheduler task

  std::size_t points() const;  // the product of the axis counts
  std::size_t tasks() const;   // ceil(points / chunk)
  // The axis values of grid point `index`, the last axis fastest.
  std::vector<double> values(std::size_t index) const;
  // A hash of everything that decides the results (not the chunk): a point file written under
  // another plan is not reused. look and at_speed enter only when look is given, and the system
  // method only when it is sparse, so a plan without them hashes (and is written) as if those
  // options did not exist.
  std::string fingerprint() const;
};

std::string plan_json(const Plan& plan);
// Throws DataFileError(file, ...) when the text is not a plan.
Plan read_plan_json(const std::string& text, const std::string& file);

}  // namespace dynalist::study
