// `dynalist sweep`: options, the sweep, the summary on stdout and the JSON/CSV/plot files.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "sweep_options.hpp"
#include "system_method_options.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/core/output_file.hpp"
#include "dynalist/cli/output_paths.hpp"
#include "dynalist/cli/progress_line.hpp"
#include "dynalist/cli/sweep.hpp"
#include "dynalist/cli/text_file.hpp"
#include "dynalist/plot/root_locus.hpp"
#include "dynalist/report/sweep_summary.hpp"

namespace dynalist::cli {
namespace detail {

std::vector<OptionSpec> sweep_range_options(double& from, double& to, double& tolerance, int& steps) {
  return {number({"--from"}, from), number({"--to"}, to), number({"--tolerance"}, tolerance),
          whole({"--steps"}, steps, 1, 1e6, "positive whole number")};
}

std::string check_sweep_range(double from, double to, double tolerance) {
  if (!(tolerance > 0 && tolerance < 0.1)) return "--tolerance must be between 0 and 0.1";
  if ((from != 0 || to != 0) && !(from > 0 && to > from)) return "the sweep needs 0 < --from < --to";
  return "";
}

std::string check_tracked_modes(int least_damped, const std::string& command) {
  if (least_damped < 1) return "--least-damped must be at least 1 in a " + command + " (the modes tracked at each speed)";
  return "";
}

}  // namespace detail

std::string sweep_usage() {
  return "usage: dynalist sweep [--from V0 --to V1 --steps N] [--tolerance T] [--threads N]\n"
         "                      [--system-method dense|sparse [--least-damped K]]\n"
         "                      [--length-unit ft|m|in] [--json F] [--csv F] [--plots P]\n"
         "                      [--no-sensitivities] [--quiet] DECK\n"
         "Runs the deck's Segment 1-3 cases in memory at each velocity (every wheelset element),\n"
         "tracks the system modes by eigenvector correlation and reports the critical speed.\n"
         "Defaults: 0.1x to 2x the deck's wheelset velocity, 50 steps, tolerance 1e-6 relative.\n"
         "--system-method sparse tracks the K least-damped modes of the assembled sparse system\n"
         "at each speed (default K = 10; a conjugate pair counts as two) instead of every mode of\n"
         "the dense eigen solve (the default, dense): for long trains.\n"
         "Velocities are in the deck's length unit per second: --length-unit names it (the 1976\n"
         "decks carry none; the sample decks are in feet), else \"length units/s\".\n"
         "Progress (sweep speed k of N, bisection, sensitivities) goes to standard error; --quiet: none.\n";
}

ParsedSweep parse_sweep_options(const std::vector<std::string>& args) {
  ParsedSweep p;
  auto& o = p.options;
  bool least_damped_given = false;
  using namespace detail;
  CommandSyntax syntax{
      {
          flag({"-h", "--help"}, p.help),
          whole({"--threads"}, o.threads, 0, 1e6, "non-negative whole number"),
          text({"--json"}, o.json),
          text({"--csv"}, o.csv),
          text({"--plots"}, o.plots),
          choice<std::string>({"--length-unit"}, o.length_unit, {{"ft", "ft"}, {"m", "m"}, {"in", "in"}}),
          flag({"--no-sensitivities"}, o.sensitivities, false),
          flag({"--quiet"}, o.quiet),
      },
      [&](const std::string& a) {
        if (!o.deck.empty()) return "more than one deck given ('" + o.deck + "' and '" + a + "')";
        o.deck = a;
        return std::string();
      },
      [](const std::string& a) { return "unknown sweep option " + a; }};
  for (auto& spec : sweep_range_options(o.from, o.to, o.tolerance, o.steps)) syntax.options.push_back(std::move(spec));
  for (auto& spec : system_method_options(o.system_method, o.least_damped, least_damped_given))
    syntax.options.push_back(std::move(spec));
  p.error = parse_command_line(args, syntax);
  if (!p.error.empty()) return p;
  if (p.help) return p;
  p.error = o.deck.empty() ? "no deck given" : check_sweep_range(o.from, o.to, o.tolerance);
  // "-" is standard output in a run (`--json -`); here the summary has it, and a file named "-"
  // would be a surprise.
  for (const auto& [option, path] : {std::pair{"--json", &o.json}, std::pair{"--csv", &o.csv}})
    if (p.error.empty() && *path == "-")
      p.error = std::string(option) + " - : the sweep's summary goes to standard output; give " + option + " a file";
  if (p.error.empty()) p.error = check_system_method(o.system_method, least_damped_given);
  if (p.error.empty()) p.error = check_tracked_modes(o.least_damped, "sweep");
  return p;
}

int run_sweep_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ParsedSweep parsed = parse_sweep_options(args);
  if (parsed.help) {
    out << sweep_usage();
    return 0;
  }
  if (!parsed.error.empty()) {
    err << "dynalist sweep: error: " << parsed.error << '\n' << sweep_usage();
    return static_cast<int>(ExitStatus::input_error);
  }
  SweepOptions o = parsed.options;
  // The outputs before any work: none may be the deck or another output (exit 1), each must be
  // writable (exit 2), so that a wrong path costs no sweep and a deck is never overwritten.
  std::vector<NamedOutput> outputs{{"", "", "the summary", true}};
  if (!o.json.empty()) outputs.push_back({"--json", o.json, "the JSON results"});
  if (!o.csv.empty()) outputs.push_back({"--csv", o.csv, "the CSV table"});
  if (!o.plots.empty() && plot::plot_target(o.plots) == plot::PlotTarget::pdf) outputs.push_back({"--plots", o.plots, "the plots"});
  if (const std::string clash = outputs_error(o.deck, outputs); !clash.empty()) {
    err << "dynalist sweep: error: " << clash << '\n';
    return static_cast<int>(ExitStatus::input_error);
  }
  Diagnostics diags;
  try {
    if (!o.json.empty()) core::check_output_path(o.json);
    if (!o.csv.empty()) core::check_output_path(o.csv);
    if (!o.plots.empty()) plot::check_plot_path(o.plots);
    deck::Deck deck = deck::read_deck(o.deck, diags);
    for (const auto& d : diags.items()) err << format(d) << '\n';
    if (!request::has_wheelsets(deck.cases))
      err << deck::deck_name(o.deck) << ": warning: the deck has no wheelset element; its modes do not depend on speed\n";
    const request::VelocityRange range = request::sweep_range(deck, {o.from, o.to});
    o.from = range.from;
    o.to = range.to;
    const std::vector<deck::Case>& cases = deck.cases;
    const bool sparse = o.system_method == SystemMethod::sparse;
    const int count = o.least_damped;
    solve::SweepEvaluator eval = [&cases, sparse, count](double v) {
      return sparse ? sparse_sweep_sample(cases, v, count) : sweep_sample(cases, v);
    };
    // Progress goes to standard error only; it is gone (a terminal line cleared) before the summary.
    std::unique_ptr<core::Progress> progress = make_stderr_progress(o.quiet);
    const solve::TrackedSweep sweep =
        solve::run_sweep(eval, solve::velocity_grid(o.from, o.to, o.steps), o.threads, *progress);
    const solve::CriticalSpeed crit = solve::find_critical_speed(eval, sweep, o.tolerance, *progress);

    std::vector<Sensitivity> sens;
    if (o.sensitivities && crit.kind != solve::CriticalSpeed::Kind::stable)
      sens = sparse ? sparse_sensitivities(cases, crit.velocity, crit.column, count, *progress)
                    : sensitivities(cases, crit.velocity, crit.column, *progress);
    progress.reset();

    // Summary.
    report::SweepSummary summary{deck.title, o.from, o.to, o.steps, sweep.modes(), report::velocity_unit(o.length_unit),
                                 sparse, crit, {}};
    for (const Sensitivity& s : sens) summary.sensitivities.push_back({s.parameter.name, s.parameter.value, s.relative});
    out << report::sweep_summary(summary);
    nlohmann::json jc;
    if (crit.kind == solve::CriticalSpeed::Kind::stable) {
      jc = {{"kind", "stable"}};
    } else {
      const bool everywhere = crit.kind == solve::CriticalSpeed::Kind::unstable_everywhere;
      jc = {{"kind", everywhere ? "unstable_everywhere" : "critical"},
            {"mode", crit.mode + 1},
            {"velocity", crit.velocity},
            {"re", crit.eigenvalue.real()},
            {"im", crit.eigenvalue.imag()},
            {"frequency_hz", crit.frequency_hz},
            {"principal_u", crit.principal_u}};
      if (!everywhere) jc["bracket"] = {crit.bracket_lo, crit.bracket_hi};
    }
    nlohmann::json js = nlohmann::json::array();
    for (const Sensitivity& s : sens)
      js.push_back({{"parameter", s.parameter.name},
                    {"value", s.parameter.value},
                    {"d_re", s.derivative.real()},
                    {"d_im", s.derivative.imag()},
                    {"relative", s.relative}});

    // Tables.
    nlohmann::json rows = nlohmann::json::array();
    std::ostringstream csv;
    csv << "velocity,mode,re,im,frequency_hz,damping_ratio\n";
    plot::LocusJob job;
    job.title = deck.title;
    job.velocity_unit = summary.velocity_unit;
    job.method = report::system_method_line(summary);
    if (crit.kind == solve::CriticalSpeed::Kind::critical) job.critical_velocity = crit.velocity;
    if (crit.kind != solve::CriticalSpeed::Kind::stable) job.critical_mode = crit.mode;
    if (crit.kind == solve::CriticalSpeed::Kind::critical)
      job.critical_point = plot::LocusPoint{crit.velocity, crit.mode, crit.eigenvalue.real(), crit.eigenvalue.imag(),
                                            solve::damping_ratio(crit.eigenvalue)};
    for (std::size_t k = 0; k < sweep.samples.size(); ++k)
      for (int j = 0; j < sweep.modes(); ++j) {
        const cplx l = sweep.eigenvalue(static_cast<int>(k), j);
        const double v = sweep.samples[k].velocity, f = solve::frequency_hz(l), z = solve::damping_ratio(l);
        rows.push_back({{"velocity", v}, {"mode", j + 1}, {"re", l.real()}, {"im", l.imag()}, {"frequency_hz", f},
                        {"damping_ratio", z}});
        csv << format_double("%.9g", v) << ',' << j + 1 << ',' << format_double("%.9g", l.real()) << ',' << format_double("%.9g", l.imag()) << ',' << format_double("%.9g", f) << ',' << format_double("%.9g", z) << '\n';
        job.points.push_back({v, j, l.real(), l.imag(), z});
      }
    if (!o.csv.empty()) write_text_atomic(o.csv, csv.str());
    nlohmann::json files = nlohmann::json::array();
    if (!o.plots.empty()) {
      auto sink = plot::PlotSink::open(o.plots);
      plot::render_sweep_plots(job, *sink);
      sink->close();
      for (const auto& f : sink->files()) files.push_back(f);
    }
    if (!o.json.empty()) {
      nlohmann::json j = {{"program", "dynalist"}, {"command", "sweep"}, {"deck", o.deck}, {"title", deck.title},
                          {"velocity_unit", summary.velocity_unit}, {"from", o.from}, {"to", o.to}, {"steps", o.steps}, {"tolerance", o.tolerance},
                          {"system_method", sparse ? "sparse" : "dense"}, {"modes_tracked", sweep.modes()},
                          {"critical", jc}, {"sensitivities", js}, {"modes", rows}, {"plots", files}};
      if (sparse) j["least_damped"] = count;
      write_text_atomic(o.json, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    }
  } catch (const InputError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::input_error);
  } catch (const DataFileError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::datafile_error);
  } catch (const NumericalError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::numerical_failure);
  } catch (const std::bad_alloc&) {
    err << deck::deck_name(o.deck) << ": error: out of memory\n";
    return static_cast<int>(ExitStatus::numerical_failure);
  }
  return 0;
}

}  // namespace dynalist::cli
