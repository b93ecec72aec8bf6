// `dynalist train-deck`: options, the generated deck on stdout or in a file.
#include "dynalist/cli/train_deck_command.hpp"

#include <stdexcept>

#include "option_table.hpp"
#include "dynalist/cli/text_file.hpp"
#include "dynalist/core/error.hpp"

namespace dynalist::cli {

std::string train_deck_usage() {
  return "usage: dynalist train-deck --cars N [--coupler-stiffness K] [--coupler-damping C]\n"
         "                           [--car-length L] [--nfreq N] [--no-periodic] [--plots] [--vectors]\n"
         "                           [--g-matrix] [-o FILE]\n"
         "Writes a deck for N Sample Problem 1 cars (4-mode flexible car, two COMGEN trucks each)\n"
         "joined by lateral couplers (K lb/ft, default 1e6; C lb s/ft, default 1e3), one wheelset\n"
         "force card per axle lagged by its distance along the train (cars L ft apart, default 100,\n"
         "at least 91: a car's axles span 91 ft), NFREQ frequencies (default 150) and SP1's periodic\n"
         "input unless --no-periodic.\n"
         "--vectors asks for the system eigenvector printout (otherwise INOVEC=1: tables only),\n"
         "--g-matrix for the constraint matrix G by rows (otherwise IMATX=1 in Segment 3).\n"
         "The deck goes to standard output, or whole (or not at all) to FILE with -o.\n";
}

ParsedTrainDeck parse_train_deck_options(const std::vector<std::string>& args) {
  ParsedTrainDeck p;
  auto& o = p.options;
  bool cars_given = false;
  using namespace detail;
  const auto unknown = [](const std::string& a) { return "unknown train-deck option or argument '" + a + "'"; };
  const CommandSyntax syntax{
      {
          flag({"-h", "--help"}, p.help),
          whole_number({"--cars"}, 1, 1e6, "positive whole number",
                       [&](long n) {
                         o.cars = static_cast<int>(n);
                         cars_given = true;
                       }),
          whole({"--nfreq"}, o.nfreq, 1, 1e6, "positive whole number"),
          number({"--coupler-stiffness"}, o.coupler_stiffness),
          number({"--coupler-damping"}, o.coupler_damping),
          number({"--car-length"}, o.car_length),
          flag({"--no-periodic"}, o.periodic, false),
          flag({"--plots"}, o.plots),
          flag({"--vectors"}, o.vectors),
          flag({"--g-matrix"}, o.g_matrix),
          text({"--output", "-o"}, p.output),
      },
      unknown, unknown};
  p.error = parse_command_line(args, syntax);
  if (!p.error.empty()) return p;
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
