// Plots of a parameter study: the critical speed against the first varied parameter, one curve
// per value of the second; and, for two or more axes, a filled contour map of the critical speed
// over the first two. Points without a critical speed (stable or unstable throughout) are gaps.
#pragma once
#include <string>
#include <vector>

#include "dynalist/plot/plots.hpp"

namespace dynalist::plot {

struct StudyPlotJob {
  std::string title;
  std::vector<std::string> axis_names;           // as given to --vary
  std::vector<std::vector<double>> axis_values;  // each axis's grid values
  // One per grid point in grid order (last axis fastest); NaN where there is no critical speed.
  std::vector<double> critical_speed;
  double size_in = 8.5;
};

// Draws "study_critical_speed" and, with two or more axes, "study_critical_speed_map"; axes past
// the second are held at their first value. Returns the number of pages.
int render_study_plots(const StudyPlotJob& job, PlotSink& sink);

}  // namespace dynalist::plot
