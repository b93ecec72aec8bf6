// Fixed-format card decoding with Fortran edit descriptors: Iw, Fw.d, Ew.d, nX, repeat counts,
// groups "(2I5,3F15.0)". Blank fields read as zero, embedded blanks ignored, a Fw.d field
// without a decimal point has d implied decimals, exponents with or without 'E'.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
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

// Throws InputError naming deck:card:column and the field name when a field is not a number:
// "<card_kind>: field SP is not a number: 'SE6'" at the first non-blank column of the field.
// `names` (optional) gives the field names for messages, in order of the value fields.
// Also accepts Dw.d (read like F). A format wider than 80 columns is a programming error
// (std::invalid_argument), as is a malformed format.
// With `diags`, two warnings at the card (docs/errors.md): non-blank text in columns the format
// does not read (nX, or past its last field) names its columns and is ignored; a field with
// blanks after its first character whose value changes when those blanks are read as zeros (as
// the 1976 reader read them) says how it was read and how the 1976 reader read it.
std::vector<Field> decode_fields(const Card& card, const std::string& format, const std::string& deck_name,
                                 const std::vector<std::string>& names = {}, const std::string& card_kind = "card",
                                 Diagnostics* diags = nullptr);

// One field's text (already cut out of the card) read as Iw or Fw.d; false when it is not a
// number (the functions return false). Exposed for tests and for the namelist reader's error messages.
struct FieldText {
  double value = 0.0;
  bool blank = true;
};
bool read_integer_field(const std::string& text, FieldText& out);
bool read_real_field(const std::string& text, int implied_decimals, FieldText& out);

}  // namespace dynalist::deck
