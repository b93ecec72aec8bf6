// Where a piece of input came from: deck file, card (1-based line), column (1-based).
#pragma once
#include <string>

namespace dynalist {

struct SourceLoc {
  std::string deck;  // file name as the user gave it
  int card = 0;      // 1-based card (line) number; 0 = unknown
  int column = 0;    // 1-based column; 0 = whole card
};

// "deck:12:7" (column omitted when 0, card omitted when 0).
std::string to_string(const SourceLoc& loc);

}  // namespace dynalist
