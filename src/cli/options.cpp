#include "dynalist/cli/options.hpp"

#include <filesystem>
#include <optional>

#include "dynalist/core/memory.hpp"
#include "option_table.hpp"
#include "system_method_options.hpp"

namespace dynalist::cli {
std::string version_text() { return "dynalist 0.1.0 (DYNALIST II, FRA 1976, reimplemented)\n"; }

std::string usage_text() {
  return R"(usage: dynalist [options] DECK
       dynalist sweep [sweep options] DECK   (critical-speed search: dynalist sweep --help)
       dynalist train-deck --cars N [-o FILE] (write an N-car train deck: dynalist train-deck --help)
       dynalist compare OLD NEW              (two listings number by number: dynalist compare --help)

Runs a DYNALIST II card deck: Segment 1 (components), 2 (edit the component data file),
3 (synthesis and system modes) and 4 (response), as its stacked cases say. A DECK of -
reads the deck from standard input (named <stdin> in messages). No output may be the deck.

options:
  -o, --output FILE        write the listing to FILE (default standard output, also for -o -)
  --tapes DIR              folder holding TAPE10, TAPE11, TAPE12 (default: current folder;
                           created by a run that writes tapes before reading any)
  --json FILE              write machine-readable results (docs/json.md); --json - writes them
                           to standard output (the listing then needs -o FILE)
  --csv DIR                write each table as a CSV file in DIR (created when missing;
                           docs/csv.md): eigenvalues, response curves, PSD statistics,
                           periodic extremes; the numbers are the JSON's
  --plots PATH             plots: PATH.pdf (one multi-page PDF) or DIR/ (one PNG per plot)
                           (default: beside the listing as <listing>.pdf, or <deck>.pdf)
  --no-plots               draw no plots even when IPLOT=1
  --check                  read and validate the deck without running it (every check that
                           needs no tape, the components named against TAPE10 when the tapes
                           folder holds one); print what was understood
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
  --max-memory SIZE        refuse a case whose dense matrices need more than SIZE (512M, 4G,
                           bytes; default the lower of physical memory and the address-space
                           limit, ulimit -v); the estimate is made before anything is allocated
  --threads N              threads for the work above the BLAS (Segment 4's frequencies;
                           default every core); the BLAS runs on one thread, so the results
                           are the same bytes for any N and any OPENBLAS_NUM_THREADS
  --no-echo                do not echo the input cards at the top of the listing
  --quiet                  no progress on standard error (otherwise work that takes more than
                           a second shows its segment and case and "frequency k of N")
  --version                print the version
  -h, --help               print this help

exit status: 0 success, 1 input error, 2 data-file error, 3 numerical failure
)";
}

namespace {

// --max-size N: every guard at least N (an array may hold 40 values per dimension).
void raise_limits(SizeLimits& limits, long n) {
  limits.max_dimension = n;
  if (limits.max_subscript < n) limits.max_subscript = n;
  if (limits.max_array_elements < n * 40) limits.max_array_elements = n * 40;
  if (limits.max_frequencies < n) limits.max_frequencies = n;
  if (limits.max_fourier_terms < n) limits.max_fourier_terms = n;
  if (limits.max_time_points < n) limits.max_time_points = n;
}

}  // namespace

namespace detail {

std::vector<OptionSpec> system_method_options(SystemMethod& method, int& least_damped, bool& least_damped_given) {
  return {choice<SystemMethod>({"--system-method"}, method, {{"dense", SystemMethod::dense}, {"sparse", SystemMethod::sparse}}),
          whole_number({"--least-damped"}, 0, 1e9, "whole number >= 0", [&least_damped, &least_damped_given](long n) {
            least_damped = static_cast<int>(n);
            least_damped_given = true;
          })};
}

std::string check_system_method(SystemMethod method, bool least_damped_given) {
  if (least_damped_given && method != SystemMethod::sparse)
    return "--least-damped applies to --system-method sparse only (the dense method finds every mode)";
  return "";
}

}  // namespace detail

ParsedOptions parse_options(const std::vector<std::string>& args) {
  ParsedOptions r;
  Options& o = r.options;
  bool least_damped_given = false;
  using namespace detail;
  CommandSyntax syntax{
      {
          flag({"-h", "--help"}, o.show_help),
          flag({"--version"}, o.show_version),
          text({"--output", "-o"}, o.output),
          text({"--tapes"}, o.tapes),
          text({"--json"}, o.json),
          text({"--csv"}, o.csv),
          text({"--plots"}, o.plots),
          flag({"--no-plots"}, o.no_plots),
          flag({"--check"}, o.check),
          flag({"--strict-limits"}, o.strict_limits),
          flag({"--no-echo"}, o.no_echo),
          flag({"--quiet"}, o.quiet),
          choice<solve::ResponseMethod>({"--response-method"}, o.response_method,
                                        {{"modal", solve::ResponseMethod::modal}, {"direct", solve::ResponseMethod::direct}}),
          whole_number({"--max-size"}, 1, 1e15, "positive whole number", [&](long n) { raise_limits(o.limits, n); }),
          whole({"--threads"}, o.threads, 1, 1e6, "positive whole number"),
          {{"--max-memory"}, true,
           [&](const std::string& name, const std::string& v) {
             const std::optional<double> bytes = core::parse_size(v);
             if (!bytes) return name + " needs a size such as 512M or 4G, not '" + v + "'";
             o.max_memory = *bytes;
             return std::string();
           }},
      },
      [&](const std::string& a) {
        if (!o.deck.empty()) return "only one deck may be given ('" + o.deck + "' and '" + a + "')";
        o.deck = a;
        return std::string();
      },
      [](const std::string& a) { return "unknown option '" + a + "' (see --help)"; }};
  for (auto& spec : system_method_options(o.system_method, o.least_damped, least_damped_given))
    syntax.options.push_back(std::move(spec));
  r.error = parse_command_line(args, syntax);
  if (!r.error.empty()) return r;
  if (r.error = check_system_method(o.system_method, least_damped_given); !r.error.empty()) return r;
  if (o.deck.empty() && !o.show_help && !o.show_version) r.error = "no deck given (see --help)";
  if (r.error.empty() && o.csv == kStandardOutput)
    r.error = "--csv - : the CSV tables are one file per table and need a folder (--csv DIR)";
  const bool listing_on_stdout = o.output.empty() || o.output == kStandardOutput;
  if (r.error.empty() && o.json == kStandardOutput && listing_on_stdout && !o.check)
    r.error = "--json - and the listing would both go to standard output: give the listing a file with -o FILE";
  return r;
}

std::string default_plot_path(const Options& options) {
  namespace fs = std::filesystem;
  const bool listing_on_stdout = options.output.empty() || options.output == kStandardOutput;
  fs::path base = !listing_on_stdout ? fs::path(options.output)
                  : options.deck == "-" ? fs::path("stdin")
                                        : fs::path(options.deck).filename();
  base.replace_extension(".pdf");
  return base.string();
}

}  // namespace dynalist::cli
