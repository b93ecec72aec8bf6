#include "dynalist/cli/options.hpp"

#include <filesystem>

#include "arg_values.hpp"

namespace dynalist::cli {
using detail::take_value;

std::string version_text() { return "dynalist 0.1.0 (DYNALIST II, FRA 1976, reimplemented)\n"; }

std::string usage_text() {
  return R"(usage: dynalist [options] DECK
       dynalist sweep [sweep options] DECK   (critical-speed search: dynalist sweep --help)
       dynalist train-deck --cars N [-o FILE] (write an N-car train deck: dynalist train-deck --help)

Runs a DYNALIST II card deck: Segment 1 (components), 2 (edit the component data file),
3 (synthesis and system modes) and 4 (response), as its stacked cases say.

options:
  -o, --output FILE        write the listing to FILE (default: standard output)
  --tapes DIR              folder holding TAPE10, TAPE11, TAPE12 (default: current folder)
  --json FILE              write machine-readable results (docs/json.md)
  --plots PATH             plots: PATH.pdf (one multi-page PDF) or DIR/ (one PNG per plot)
                           (default: beside the listing as <listing>.pdf, or <deck>.pdf)
  --no-plots               draw no plots even when IPLOT=1
  --check                  read and validate the deck only; print what was understood
  --strict-limits          enforce the 1976 program limits of Section 2.6 as errors
  --response-method M      modal (default) or direct: solve the assembled sparse system at
                           every frequency instead of modal superposition (no truncation error)
  --system-method M        dense (default) or sparse: Segment 3 keeps the assembled sparse
                           system on the M.D.F. without a dense eigen solve (long trains);
                           Segment 4 then uses the direct method automatically
  --least-damped K         with --system-method sparse: list the K least-damped system
                           eigenvalues (default 0 = none; a conjugate pair counts as two)
  --max-size N             raise the size guards to at least N (defaults: 100000 per dimension,
                           1000000 for NFREQ and NTIME, 100000 for NFOUR)
  --no-echo                do not echo the input cards at the top of the listing
  --version                print the version
  -h, --help               print this help

exit status: 0 success, 1 input error, 2 data-file error, 3 numerical failure
)";
}

ParsedOptions parse_options(const std::vector<std::string>& args) {
  ParsedOptions r;
  Options& o = r.options;
  bool least_damped_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto is = [&](const char* name) { return a == name || a.rfind(std::string(name) + "=", 0) == 0; };
    std::string v;
    if (a == "-h" || a == "--help") {
      o.show_help = true;
    } else if (a == "--version") {
      o.show_version = true;
    } else if (a == "-o" || is("--output")) {
      if (!take_value(args, i, "--output", o.output, r.error)) return r;
    } else if (is("--tapes")) {
      if (!take_value(args, i, "--tapes", o.tapes, r.error)) return r;
    } else if (is("--json")) {
      if (!take_value(args, i, "--json", o.json, r.error)) return r;
    } else if (is("--plots")) {
      if (!take_value(args, i, "--plots", o.plots, r.error)) return r;
    } else if (a == "--no-plots") {
      o.no_plots = true;
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--strict-limits") {
      o.strict_limits = true;
    } else if (a == "--no-echo") {
      o.no_echo = true;
    } else if (is("--response-method")) {
      if (!take_value(args, i, "--response-method", v, r.error)) return r;
      if (v == "modal") o.response_method = solve::ResponseMethod::modal;
      else if (v == "direct") o.response_method = solve::ResponseMethod::direct;
      else {
        r.error = "--response-method must be 'modal' or 'direct', not '" + v + "'";
        return r;
      }
    } else if (is("--system-method")) {
      if (!take_value(args, i, "--system-method", v, r.error)) return r;
      if (v == "dense") o.system_method = SystemMethod::dense;
      else if (v == "sparse") o.system_method = SystemMethod::sparse;
      else {
        r.error = "--system-method must be 'dense' or 'sparse', not '" + v + "'";
        return r;
      }
    } else if (is("--least-damped")) {
      if (!take_value(args, i, "--least-damped", v, r.error)) return r;
      long n = -1;
      if (!detail::parse_whole(v, 0, 1e9, n)) {
        r.error = "--least-damped needs a whole number >= 0, not '" + v + "'";
        return r;
      }
      o.least_damped = static_cast<int>(n);
      least_damped_given = true;
    } else if (is("--max-size")) {
      if (!take_value(args, i, "--max-size", v, r.error)) return r;
      long n = 0;
      if (!detail::parse_whole(v, 1, 1e15, n)) {
        r.error = "--max-size needs a positive whole number, not '" + v + "'";
        return r;
      }
      o.limits.max_dimension = n;
      if (o.limits.max_subscript < n) o.limits.max_subscript = n;
      if (o.limits.max_array_elements < n * 40) o.limits.max_array_elements = n * 40;
      if (o.limits.max_frequencies < n) o.limits.max_frequencies = n;
      if (o.limits.max_fourier_terms < n) o.limits.max_fourier_terms = n;
      if (o.limits.max_time_points < n) o.limits.max_time_points = n;
    } else if (!a.empty() && a[0] == '-' && a != "-") {
      r.error = "unknown option '" + a + "' (see --help)";
      return r;
    } else if (o.deck.empty()) {
      o.deck = a;
    } else {
      r.error = "only one deck may be given ('" + o.deck + "' and '" + a + "')";
      return r;
    }
  }
  if (least_damped_given && o.system_method != SystemMethod::sparse) {
    r.error = "--least-damped applies to --system-method sparse only (the dense method finds every mode)";
    return r;
  }
  if (o.deck.empty() && !o.show_help && !o.show_version) r.error = "no deck given (see --help)";
  return r;
}

std::string default_plot_path(const Options& options) {
  namespace fs = std::filesystem;
  fs::path base = options.output.empty() ? fs::path(options.deck).filename() : fs::path(options.output);
  base.replace_extension(".pdf");
  return base.string();
}

}  // namespace dynalist::cli
