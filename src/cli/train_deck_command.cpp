// `dynalist train-deck`: options, the generated deck on stdout or in a file.
#include "dynalist/cli/train_deck_command.hpp"

#include <stdexcept>

#include "arg_values.hpp"
#include "dynalist/cli/text_file.hpp"
#include "dynalist/core/error.hpp"

namespace dynalist::cli {

std::string train_deck_usage() {
  return "usage: dynalist train-deck --cars N [--coupler-stiffness K] [--coupler-damping C]\n"
         "                           [--car-length L] [--nfreq N] [--no-periodic] [--plots] [-o FILE]\n"
         "Writes a deck for N Sample Problem 1 cars (4-mode flexible car, two COMGEN trucks each)\n"
         "joined by lateral couplers (K lb/ft, default 1e6; C lb s/ft, default 1e3), one wheelset\n"
         "force card per axle lagged by its distance along the train (cars L ft apart, default 100),\n"
         "NFREQ frequencies (default 150) and SP1's periodic input unless --no-periodic.\n"
         "The deck goes to standard output, or whole (or not at all) to FILE with -o.\n";
}

ParsedTrainDeck parse_train_deck_options(const std::vector<std::string>& args) {
  ParsedTrainDeck p;
  auto& o = p.options;
  bool cars_given = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string a = detail::option_name(args[i]);
    auto value = [&](std::string& v) { return detail::take_value(args, i, a, v, p.error); };
    std::string v;
    if (args[i] == "-h" || args[i] == "--help") {
      p.help = true;
    } else if (a == "--cars" || a == "--nfreq") {
      long n = 0;
      if (!value(v)) return p;
      if (!detail::parse_whole(v, 1, 1e6, n)) {
        p.error = a + " needs a positive whole number, not '" + v + "'";
        return p;
      }
      (a == "--cars" ? o.cars : o.nfreq) = static_cast<int>(n);
      cars_given = cars_given || a == "--cars";
    } else if (a == "--coupler-stiffness" || a == "--coupler-damping" || a == "--car-length") {
      if (!value(v)) return p;
      double d = 0;
      if (!detail::parse_number(v, d)) {
        p.error = a + " needs a number, not '" + v + "'";
        return p;
      }
      (a == "--coupler-stiffness" ? o.coupler_stiffness : a == "--coupler-damping" ? o.coupler_damping : o.car_length) = d;
    } else if (args[i] == "--no-periodic") {
      o.periodic = false;
    } else if (args[i] == "--plots") {
      o.plots = true;
    } else if (a == "-o" || a == "--output") {
      if (!value(p.output)) return p;
    } else {
      p.error = "unknown train-deck option or argument '" + args[i] + "'";
      return p;
    }
  }
  if (p.help) return p;
  if (!cars_given) {
    p.error = "--cars N is required";
    return p;
  }
  try {
    (void)deckgen::train_sizes(o);  // the generator's own range checks, as a usage error
  } catch (const std::invalid_argument& e) {
    p.error = e.what();
  }
  return p;
}

int run_train_deck_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ParsedTrainDeck parsed = parse_train_deck_options(args);
  if (parsed.help) {
    out << train_deck_usage();
    return 0;
  }
  if (!parsed.error.empty()) {
    err << "dynalist train-deck: error: " << parsed.error << '\n' << train_deck_usage();
    return static_cast<int>(ExitStatus::input_error);
  }
  const std::string deck = deckgen::train_deck(parsed.options);
  if (parsed.output.empty()) {
    out << deck;
    return 0;
  }
  try {
    write_text_atomic(parsed.output, deck);
  } catch (const DataFileError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::datafile_error);
  }
  return 0;
}

}  // namespace dynalist::cli
