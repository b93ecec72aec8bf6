// Running the real executable on a deck in a fresh tapes folder.
#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::testing {

struct DeckRun {
  int status = -1;
  std::string listing;  // the -o file
  std::string output;   // stdout + stderr
  nlohmann::json json;  // the --json file (null when not written)
};

// Runs `dynalist [extra] --tapes TAPES -o OUT/<stem>.lst --json OUT/<stem>.json DECK` from the
// source folder (deck paths relative to it).
DeckRun run_deck(const std::string& deck, const std::filesystem::path& tapes, const std::filesystem::path& out,
                 const std::string& extra = "--no-plots");

}  // namespace dynalist::testing
