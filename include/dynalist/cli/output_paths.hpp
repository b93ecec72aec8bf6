// The outputs of a `dynalist` run checked before any case runs, so that a wrong path costs no
// computing: an output that is the deck file itself, a --plots path of the wrong kind, a folder
// that cannot take the JSON or the plots.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dynalist/cli/options.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {

// True when a case of the deck draws plots (Segment 4 with IPLOT=1) and --no-plots is not given.
bool plots_wanted(const Options& options, const deck::Deck& deck);

// "" or the usage error (exit 1) for a --plots path that is neither a .pdf nor a folder.
std::string plot_path_error(const Options& options);

// An output file of a command and what messages call it: {"--json", "run.json", "the JSON
// results"}, or standard output (its path is then not used).
struct NamedOutput {
  std::string option;  // "-o", "--json", "--plots", "--tapes", "the default plot file"
  std::string path;
  std::string what;    // "the listing"
  bool standard_output = false;
};

// "" or the usage error (exit 1) for an output that is the deck file itself. Files are compared
// by identity (st_dev and st_ino, links followed), not by name; a deck read from standard input
// ("-") is compared when that is a file.
std::string deck_overwrite_error(const std::string& deck, const std::vector<NamedOutput>& outputs);

// "" or the usage error (exit 1) for two outputs that are one file, so that one would replace
// the other: compared by identity when the file exists, else by the absolute path with the
// folders' links resolved; standard output too (redirected to a file, or a pipe that --json
// /dev/stdout would reach as well). A terminal or device (/dev/null) takes any number of outputs,
// and the tapes, named TAPE10..12 in one folder, are never one file with each other.
std::string same_file_error(const std::vector<NamedOutput>& outputs);

// deck_overwrite_error, else same_file_error: the first reason the outputs may not be written.
std::string outputs_error(const std::string& deck, const std::vector<NamedOutput>& outputs);

// outputs_error for a run's listing (or standard output), JSON, plots (when drawn) and tapes:
// -o deck.dat, -o x --json x, a listing x.pdf beside its default plots x.pdf, a listing in the
// tapes folder named TAPE12, --json FILE while standard output is redirected to FILE.
std::string outputs_error(const Options& options, bool with_plots);

// Throws the DataFileError (exit 2) that writing the listing, the JSON, the CSV folder or the plots (when
// drawn) would meet at the end of the run: a missing or read-only folder, a folder or a file in
// the way. Leaves nothing behind.
void check_outputs_writable(const Options& options, bool with_plots);

// --csv DIR: the run's tables (report::csv_tables of the JSON cases) written in DIR, created when
// missing, each file through core::OutputFile. Throws DataFileError(DIR or the file, reason).
void write_csv_tables(const std::string& dir, const nlohmann::json& cases);

}  // namespace dynalist::cli
