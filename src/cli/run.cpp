#include "dynalist/cli/run.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include "dynalist/cli/compare_command.hpp"
#include "dynalist/cli/deck_check.hpp"
#include "dynalist/cli/driver.hpp"
#include "dynalist/cli/listed_diagnostics.hpp"
#include "dynalist/cli/listing_file.hpp"
#include "dynalist/cli/stage_times.hpp"
#include "dynalist/cli/options.hpp"
#include "dynalist/cli/output_paths.hpp"
#include "dynalist/cli/progress_line.hpp"
#include "dynalist/cli/study.hpp"
#include "dynalist/cli/sweep.hpp"
#include "dynalist/cli/train_deck_command.hpp"
#include "dynalist/core/blas_threads.hpp"
#include "dynalist/report/check_echo.hpp"

namespace dynalist::cli {
namespace {

void print_diagnostics(const Diagnostics& diags, std::ostream& err, std::size_t& printed) {
  for (; printed < diags.items().size(); ++printed) err << format(diags.items()[printed]) << '\n';
}

nlohmann::json diagnostics_json(const Diagnostics& diags) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& d : diags.items()) a.push_back(format(d));
  return a;
}

}  // namespace

int run(int argc, char** argv, std::ostream& out, std::ostream& err) {
  // Every command's BLAS calls on one thread: the same bytes for any OPENBLAS_NUM_THREADS.
  const core::ScopedBlasThreads blas(core::kBlasThreads);
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty() && args.front() == "sweep")  // `dynalist sweep ...` (src/cli/sweep_command.cpp)
    return run_sweep_command(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  if (!args.empty() && args.front() == "study")  // parameter studies (src/cli/study_command.cpp)
    return run_study_command(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  if (!args.empty() && args.front() == "train-deck")  // N-car train decks (src/cli/train_deck_command.cpp)
    return run_train_deck_command(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  if (!args.empty() && args.front() == "compare")  // listings number by number (src/cli/compare_command.cpp)
    return run_compare_command(std::vector<std::string>(args.begin() + 1, args.end()), out, err);
  ParsedOptions parsed = parse_options(args);
  if (parsed.error.empty()) parsed.error = plot_path_error(parsed.options);
  if (!parsed.error.empty()) {
    err << "dynalist: error: " << parsed.error << '\n';
    return static_cast<int>(ExitStatus::input_error);
  }
  const Options& options = parsed.options;
  if (options.show_help) {
    out << usage_text();
    return 0;
  }
  if (options.show_version) {
    out << version_text();
    return 0;
  }

  Diagnostics diags;
  std::size_t printed = 0;
  nlohmann::json results = {{"program", "dynalist"}, {"version", "0.1.0"}, {"deck", options.deck}};
  // Each case's object is written as the case ends (and kept only for the CSV tables).
  ResultsJson cases(options.json, out, !options.csv.empty());
  ExitStatus status = ExitStatus::ok;
  std::string error_text;

  std::unique_ptr<ListingFile> listing_file;
  std::unique_ptr<std::ostream> listing_file_stream;
  std::ostream* listing_stream = &out;
  // The listing, once the run is allowed to write one: a run refused by a command-line error, an
  // output-path check or the tapes lock leaves the previous listing alone; a deck or run error
  // is the run's record, and its listing, ending with the error, replaces the previous one.
  std::optional<report::Listing> listing;
  deck::Deck deck;                     // read in the try below; its cards outlive it for the listing
  std::vector<deck::Card> cards_read;  // the cards of a deck with an error, for its echo
  std::optional<ListedDiagnostics> listed;
  bool error_listed = false;
  std::optional<SourceLoc> error_loc;  // an input error's card
  std::string listing_error;           // why a deck error's listing could not be written
  auto open_listing = [&] {
    if (!options.output.empty() && options.output != kStandardOutput) {
      listing_file = std::make_unique<ListingFile>(options.output);
      listing_file_stream = std::make_unique<std::ostream>(listing_file.get());
      listing_stream = listing_file_stream.get();
    }
    listing.emplace(*listing_stream);
  };
  // Tapes are fsynced and renamed in the background while the run goes on; a failed write is
  // reported (and stops the run) at the next tape call, or at the latest below.
  const auto fs = datafile::write_behind(datafile::real_file_system());
  // Progress goes to standard error only, never to the listing or the JSON.
  std::unique_ptr<core::Progress> progress = make_stderr_progress(options.quiet || options.check);
  try {
    deck::ReadOptions read_options;
    read_options.limits = options.limits;
    stage_times().clear();
    std::optional<StageTimes::Scope> parse_time(std::in_place, stage_times(), "parse");
    const std::string deck_text = deck::read_deck_text(options.deck, options.limits);  // an unreadable deck: no listing
    const std::string name = deck::deck_name(options.deck);
    try {
      deck = deck::parse_deck(deck_text, name, diags, read_options);
    } catch (const InputError& e) {
      // A listing of the cards up to the error, unless --check (which writes none) or the listing
      // may not be written (over the deck, the JSON's folder missing): then only the message.
      if (!options.check && outputs_error(options, false).empty()) {
        try {
          check_outputs_writable(options, false);
          open_listing();
          Diagnostics again;  // the cards' own warnings are in diags already
          cards_read = deck::split_cards(deck_text, name, again);
          listed.emplace(cards_read, name, diags);
          if (options.no_echo)
            listed->list_error(*listing, &e.loc(), e.formatted());
          else
            listed->echo_to_error(*listing, e);
          error_listed = true;
        } catch (const DataFileError& refused) {
          listing_error = refused.formatted();
        }
      }
      throw;
    }
    parse_time.reset();
    results["title"] = deck.title;
    print_diagnostics(diags, err, printed);

    if (options.check) {
      check_deck(deck, options, *fs);
      report::print_check(deck, out);
      return 0;
    }

    // Every output is checked before any case runs: none may be the deck or another output, and
    // the listing, JSON and plots must have a folder to go to.
    const bool with_plots = plots_wanted(options, deck);
    if (const std::string clash = outputs_error(options, with_plots); !clash.empty()) {
      err << "dynalist: error: " << clash << '\n';
      return static_cast<int>(ExitStatus::input_error);
    }
    check_outputs_writable(options, with_plots);

    // The lock first: a run refused by it has not touched the listing.
    datafile::Tapes tapes(options.tapes, *fs);
    tapes.lock(tape_use(deck));
    open_listing();
    listed.emplace(deck.cards, name, diags);

    RunContext ctx{options, deck, *listing, diags, tapes, cases, nullptr, 0, *progress};
    {
      const StageTimes::Scope t(stage_times(), "listing");
      if (options.no_echo)
        listed->list_new(*listing);
      else
        listed->echo(*listing);
    }
    run_cases(ctx, [&] { listed->list_new(*listing); });
    if (ctx.plots) {
      ctx.plots->close();
      nlohmann::json files = nlohmann::json::array();
      for (const auto& f : ctx.plots->files()) files.push_back(f);
      results["plots"] = files;
    }
  } catch (const InputError& e) {
    status = ExitStatus::input_error;
    error_text = e.formatted();
    error_loc = e.loc();
  } catch (const DataFileError& e) {
    status = ExitStatus::datafile_error;
    error_text = e.formatted();
  } catch (const NumericalError& e) {
    status = ExitStatus::numerical_failure;
    error_text = e.formatted();
  } catch (const std::bad_alloc&) {
    status = ExitStatus::numerical_failure;
    error_text = deck::deck_name(options.deck) + ": error: out of memory (the model is too large for this machine)";
  }
  // Errors met while finishing the files: the first error decides the status; a message already
  // given (a failed tape write that also stopped the run at a later tape call) is not repeated.
  auto also = [&](ExitStatus kind, const std::string& text) {
    if (status == ExitStatus::ok) status = kind;
    if (error_text.find(text) == std::string::npos) error_text += (error_text.empty() ? "" : "\n") + text;
  };
  try {
    fs->flush();
  } catch (const DataFileError& e) {
    also(ExitStatus::datafile_error, e.formatted());
  } catch (const std::bad_alloc&) {
    also(ExitStatus::numerical_failure,
         deck::deck_name(options.deck) + ": error: out of memory (the model is too large for this machine)");
  }
  if (!listing_error.empty()) also(ExitStatus::datafile_error, listing_error);
  std::optional<StageTimes::Scope> close_time(std::in_place, stage_times(), "listing");
  if (listing && listed) {
    // The diagnostics not listed yet and the error, the listing's last lines.
    listed->list_new(*listing);
    if (!error_listed && !error_text.empty()) {
      std::istringstream lines(error_text);
      bool first = true;
      for (std::string line; std::getline(lines, line); first = false)
        listed->list_error(*listing, first && error_loc ? &*error_loc : nullptr, line);
    }
  }
  listing_stream->flush();
  if (listing_file) {
    try {
      listing_file->close();
    } catch (const DataFileError& e) {
      also(ExitStatus::datafile_error, e.formatted());
    }
  }
  close_time.reset();
  if (!options.csv.empty() && listing) {
    // The tables of the cases run, as in the JSON (a run stopped by an error has those before it);
    // like the JSON, none for a run refused before it starts.
    const StageTimes::Scope t(stage_times(), "CSV");
    try {
      write_csv_tables(options.csv, cases.kept());
    } catch (const DataFileError& e) {
      also(ExitStatus::datafile_error, e.formatted());
    }
  }
  progress.reset();  // a progress line on a terminal is cleared before the messages
  print_diagnostics(diags, err, printed);
  if (!error_text.empty()) err << error_text << '\n';

  // The JSON follows the listing's rule: a run refused before it starts (no listing opened: the
  // tapes lock, an output-path check, an unreadable deck) leaves the previous JSON as it was.
  if (!options.json.empty() && listing) {
    const StageTimes::Scope t(stage_times(), "JSON");
    results["diagnostics"] = diagnostics_json(diags);
    results["status"] = static_cast<int>(status);
    if (!error_text.empty()) results["error"] = error_text;
    try {
      cases.finish(results);  // the cases are written already
    } catch (const DataFileError& e) {
      if (error_text.find(e.formatted()) == std::string::npos) err << e.formatted() << '\n';  // not twice
      if (status == ExitStatus::ok) status = ExitStatus::datafile_error;
    }
  }
  if (stage_times_wanted()) err << stage_times().report();
  return static_cast<int>(status);
}

}  // namespace dynalist::cli

namespace dynalist::cli {

void guard_standard_descriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int placeholder = ::open("/dev/null", O_RDONLY);  // the lowest free descriptor: fd itself
    if (placeholder >= 0 && placeholder != fd) ::close(placeholder);
  }
}

int finish_standard_output(int status, ListingFile& out, std::ostream& err, int result_statuses) {
  try {
    out.close();
  } catch (const DataFileError& e) {
    err << e.formatted() << '\n';
    if (status <= result_statuses) status = static_cast<int>(ExitStatus::datafile_error);
  }
  return status;
}

int result_statuses(int argc, char** argv) { return argc > 1 && std::string_view(argv[1]) == "compare" ? 1 : 0; }

}  // namespace dynalist::cli
