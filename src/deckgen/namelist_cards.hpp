// Namelist cards as a user would punch them: column 1 blank, items packed up to a card width,
// a long value list continued on the next card by restarting it with a subscripted name.
#pragma once
#include <string>
#include <vector>

namespace dynalist::deckgen {

// Fortran real text for a namelist or an F field: "0.", "8.", "83.", ".1", "1.5E+06".
std::string fortran_real(double v);
// Right-justified in `width` columns (text longer than the field throws std::invalid_argument).
std::string right(const std::string& text, int width);

class NamelistCards {
 public:
  // `group` without the '$', e.g. "SYN"; `width` the last column a card may use.
  explicit NamelistCards(const std::string& group, int width = 72);
  // NAME=value,
  void scalar(const std::string& name, const std::string& value);
  // NAME(first)=v1,v2,...  continued as NAME(first+k)=... on further cards.
  void list(const std::string& name, const std::vector<std::string>& values, int first = 1);
  // A single already-written item such as "G(3,16)=1.," (packed like any other item).
  void item(const std::string& text);
  // The next item starts a card of its own.
  void new_card();
  // All cards, "$END" closing the last one, each card ending in '\n'.
  std::string text() const;

 private:
  int width_;
  std::vector<std::string> cards_;
};

}  // namespace dynalist::deckgen
