// `dynalist train-deck`: writes an N-car train deck (dynalist/deckgen/train_deck.hpp) to stdout
// or, whole or not at all, to a file.
#pragma once
#include <ostream>
#include <string>
#include <vector>

#include "dynalist/deckgen/train_deck.hpp"

namespace dynalist::cli {

struct ParsedTrainDeck {
  deckgen::TrainDeckOptions options;
  std::string output;  // -o FILE; empty = stdout
  std::string error;   // non-empty: usage error (exit 1)
  bool help = false;
};
// args after "train-deck". Option values are range-checked here and again by train_deck().
ParsedTrainDeck parse_train_deck_options(const std::vector<std::string>& args);
std::string train_deck_usage();

// The whole command; returns the exit status (ExitStatus values).
int run_train_deck_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace dynalist::cli
