// `dynalist train-deck`: options, the generated deck on stdout or in a file.
#include "dynalist/cli/train_deck_command.hpp"

#include <cmath>
#include <stdexcept>

#include "dynalist/cli/text_file.hpp"
#include "dynalist/core/error.hpp"

namespace dynalist::cli {
namespace {

bool to_double(const std::string& s, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(s, &used);
    return used == s.size() && std::isfinite(out);
  } catch (...) {
    return false;
  }
}

bool to_count(const std::string& s, int& out) {
  double d = 0;
  if (!to_double(s, d) || d != std::trunc(d) || d < 1 || d > 1e6) return false;
  out = static_cast<int>(d);
  return true;
}

}  // namespace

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
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= args.size()) {
        p.error = a + " needs a value";
        return false;
      }
      v = args[++i];
      return true;
    };
    std::string v;
    if (a == "-h" || a == "--help") {
      p.help = true;
    } else if (a == "--cars" || a == "--nfreq") {
      if (!value(v)) return p;
      if (!to_count(v, a == "--cars" ? o.cars : o.nfreq)) {
        p.error = a + " needs a positive whole number, not '" + v + "'";
        return p;
      }
      cars_given = cars_given || a == "--cars";
    } else if (a == "--coupler-stiffness" || a == "--coupler-damping" || a == "--car-length") {
      if (!value(v)) return p;
      double d = 0;
      if (!to_double(v, d)) {
        p.error = a + " needs a number, not '" + v + "'";
        return p;
      }
      (a == "--coupler-stiffness" ? o.coupler_stiffness : a == "--coupler-damping" ? o.coupler_damping : o.car_length) = d;
    } else if (a == "--no-periodic") {
      o.periodic = false;
    } else if (a == "--plots") {
      o.plots = true;
    } else if (a == "-o" || a == "--output") {
      if (!value(p.output)) return p;
    } else {
      p.error = "unknown train-deck option or argument '" + a + "'";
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
