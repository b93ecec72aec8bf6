// The namelist reader: ` $NAME a=1, b(2)=3*0., $END` (also `&NAME ... &END`, `/`, a bare `$`),
// spanning as many cards as it needs. Assignments are resolved at the group's end, so a matrix
// fills sequentially with the leading dimension max(declared, its `follows` size) of that group.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/core/limits.hpp"
#include "dynalist/deck/cards.hpp"
#include "dynalist/deck/group_values.hpp"

namespace dynalist::deck {

struct NamelistStart {
  std::string group;  // as written (upper-cased), e.g. "EDIT" before aliasing
  int column = 0;     // column of the '$' or '&'
};

// The group a card starts, if its first non-blank text is `$NAME` or `&NAME`; nullopt otherwise
// (a bare `$END` is not a start either).
std::optional<NamelistStart> namelist_start(const Card& card);

struct NamelistOptions {
  SizeLimits limits;
  // Where `follows` sizes not given in the group itself are found (UPDATE sizes follow COMPO).
  const GroupValues* sizes = nullptr;
};

// Reads one group starting at cards[index] (which must start it); on return `index` is the
// card after the one holding the terminator. `EDIT` is read as `EDITT` with a warning.
GroupValues read_namelist(const std::vector<Card>& cards, std::size_t& index, const std::string& deck_name,
                          Diagnostics& diags, const NamelistOptions& options = {});

// Every group of a text made only of namelist cards (no title card); for tests and tools.
std::vector<GroupValues> read_namelists(const std::string& text, const std::string& deck_name, Diagnostics& diags,
                                        const NamelistOptions& options = {});

}  // namespace dynalist::deck
