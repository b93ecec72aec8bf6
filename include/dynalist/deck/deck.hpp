// A whole legacy deck: title card and the stacked cases (START + paired group + cards).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/core/limits.hpp"
#include "dynalist/deck/cards.hpp"
#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/deck/group_values.hpp"

namespace dynalist::deck {

struct Case {
  int ntype = 0;      // 1..5
  SourceLoc loc;      // the $START token of this case
  GroupValues start;  // START as it stands for this case (values persist through the run)
  GroupValues start_given;  // only what this case's $START card(s) assigned (for --check)
  std::optional<GroupValues> group;   // COMPO / EDITT / SYN / SHAKE (none for NTYPE=5)
  std::optional<GroupValues> update;  // UPDATE, after COMPO when NEWDAT=1
  std::optional<ComgenInput> comgen;  // IGEN=1
  std::optional<TrainInput> train;    // IGEN=2,3
  std::vector<WheelsetForceCard> wheelsets;  // NWHEEL cards after SHAKE
  std::vector<int> cards;  // card numbers this case consumed (for --check)
};

struct Deck {
  std::string name;   // as given on the command line
  std::string title;  // card 1, columns 2..80, trailing blanks removed
  std::vector<Card> cards;
  std::vector<Case> cases;
  bool ended = false;  // NTYPE=5 seen
};

struct ReadOptions {
  SizeLimits limits;
};

// Parse a whole deck. Throws InputError (deck:card:column) on the first error; warnings go to diags.
Deck parse_deck(const std::string& text, const std::string& deck_name, Diagnostics& diags,
                const ReadOptions& options = {});
// The deck path that means standard input (`dynalist - < deck.dat`), and the name such a deck has
// in its diagnostics ("<stdin>:3:2: error: ...").
inline constexpr const char* kStandardInput = "-";
inline constexpr const char* kStandardInputName = "<stdin>";
std::string deck_name(const std::string& path);  // kStandardInputName for "-", else path

// The whole deck file (or standard input for "-"), read to its end. A deck that cannot be opened
// or read is an InputError at deck level with the system's reason: "cannot read the deck file: No
// such file or directory" (or "Is a directory", "Permission denied"), "error while reading the
// deck file: Input/output error". A deck longer than limits.max_deck_bytes() is refused without
// reading more than that (a regular file by its size, before any byte is read).
std::string read_deck_text(const std::string& path, const SizeLimits& limits = {});
// read_deck_text, then parse_deck under deck_name(path).
Deck read_deck(const std::string& path, Diagnostics& diags, const ReadOptions& options = {});

}  // namespace dynalist::deck
