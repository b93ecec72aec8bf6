// The one table of namelist variables (Section 3.2/3.3). The parser, the --check echo and
// docs/namelists.md are all driven from it.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::deck {

enum class VarType { integer, real };

// How an array dimension is sized. Legacy decks fill sequentially with the 1976 declared
// leading dimension; a bigger model widens it to the model's own size, named by `follows`
// (an expression over scalar variables of the same group, e.g. "NCON+NFREE", "NU", "NROWG").
struct DimSpec {
  int declared = 1;          // 1976 declaration, e.g. 25 for AMASS(25,25)
  std::string_view follows;  // "" = only the declared size (trailing dims may still grow)
  // Widen to the largest element of this integer vector of the same group (MODES: NMODE2,
  // whose largest count of retained modes is the longest column of MODES).
  std::string_view follows_max;
};

struct VarSpec {
  std::string_view group;       // START, COMPO, UPDATE, EDITT, SYN, SHAKE
  std::string_view name;        // AMASS
  VarType type = VarType::real;
  std::vector<DimSpec> dims;    // empty = scalar; at most two
  double default_value = 0.0;   // every element defaults to this
  std::string_view units;       // "Hz", "s", "in", "" ...
  std::string_view meaning;     // one line, from the manual
};

const std::vector<VarSpec>& variable_table();
const VarSpec* find_variable(std::string_view group, std::string_view name);
// The six group names in Section 3.1 order: START, COMPO, UPDATE, EDITT, SYN, SHAKE.
const std::vector<std::string_view>& group_names();
bool is_group(std::string_view name);
// Markdown for docs/namelists.md, generated from the table.
std::string namelist_reference_markdown();

}  // namespace dynalist::deck
