// Fixed-format card decoding with Fortran edit descriptors: Iw, Fw.d, Ew.d, nX, repeat counts,
// groups "(2I5,3F15.0)". Blank fields read as zero, embedded blanks ignored, a Fw.d field
// without a decimal point has d implied decimals, exponents with or without 'E'.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/location.hpp"
#include "dynalist/deck/cards.hpp"

namespace dynalist::deck {

struct Field {
  char kind = 'F';      // 'I' or 'F' (E and D read like F)
  double value = 0.0;
  bool blank = true;    // the field was all blanks
  int column = 0;       // first column of the field, 1-based
  int width = 0;
};

// Throws InputError naming deck:card:column and the field name when a field is not a number.
// `names` (optional) gives the field names for messages, in order of the value fields.
std::vector<Field> decode_fields(const Card& card, const std::string& format, const std::string& deck_name,
                                 const std::vector<std::string>& names = {});

}  // namespace dynalist::deck
