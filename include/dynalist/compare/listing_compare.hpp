// Number-by-number comparison of two listings (`dynalist compare OLD NEW`, and the golden tests).
//
// The listings are aligned by their headings (banner sentences and column headers) and, inside a
// heading, by row labels ("ROW 3", a leading coordinate or mode number, or the row's place), not
// by line numbers. The card-echo header, title lines, blank lines, page breaks (form feeds),
// underlines and the column-location rulers of matrix printouts are ignored. OLD may be typed
// or scanned from paper: numbers are read tolerantly (extra spaces, `.184`, `E` or `D`
// exponents, `1.047-01` without the exponent letter), and a
// token that looks like a number but cannot be read (`2.5J96E+03`, `--.0`, or one holding `?`,
// the typist's mark for an illegible digit) is reported and skipped.
//
// This stage knows nothing of the program that printed the listings: only text and numbers.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::compare {

// A number as printed: its value and the value of one unit in its last printed digit.
struct PrintedNumber {
  double value = 0;
  double unit = 0;         // 1E-3 for 1.021E+00 and for .184; 1 for 2542666. and for 4
  bool whole = false;      // no decimal point and no exponent: a count, coordinate or degree
  bool bare_zero = false;  // a zero printed without an exponent (.0, 0., 0): its precision is unknown
};

// Reads one token as a printed number (whole token); nullopt when it is not one.
std::optional<PrintedNumber> read_number(std::string_view token);

struct Options {
  // Equal when within `ulps` units of the last digit printed (of the less precise of the two),
  // so the default 0.5 means "NEW rounds to what OLD printed".
  double ulps = 0.5;
  // > 0: equal when they agree to this many significant digits, whatever was printed.
  int digits = 0;
  // > 0: equal when |old - new| <= rtol * max(|old|, |new|), whatever was printed.
  double rtol = 0;
  // OLD is a whole listing, not an excerpt: NEW's headings and rows that OLD lacks are
  // differences too.
  bool complete = false;
};

enum class FindingKind {
  number,          // a number differs beyond the tolerance
  text,            // a word in a data row differs
  count,           // a row holds a different number of values
  missing_in_new,  // an OLD heading or row has no counterpart in NEW
  extra_in_new,    // (complete only) a NEW heading or row has no counterpart in OLD
  unreadable,      // a token of OLD (or NEW) that cannot be read: reported and skipped
};

struct Finding {
  FindingKind kind = FindingKind::number;
  int old_line = 0;  // 1-based; 0 when the finding has no OLD line
  int new_line = 0;  // 1-based; 0 when the finding has no NEW line
  std::string section;  // the heading the row belongs to, as printed (up to its '=')
  std::string place;    // "row 3/column 2 (MAGNITUDE)", "ROW 4/column 17", "value 1"; empty for a whole section
  std::string old_text, new_text;  // the tokens (or row labels) compared
  bool is_difference() const { return kind != FindingKind::unreadable; }
};

struct Summary {
  long compared = 0;    // numbers compared
  long equal = 0;
  long different = 0;   // numbers that differ
  long text_differences = 0;    // words and value counts that differ
  long unmatched_sections = 0;  // OLD headings not found in NEW
  long unmatched_rows = 0;      // OLD rows not found in their NEW section
  long extra_sections = 0;      // NEW headings not in OLD (counted always, differences only if complete)
  long extra_rows = 0;
  long unreadable = 0;
};

struct Result {
  std::vector<Finding> findings;  // in OLD line order (extra NEW lines by NEW line)
  Summary summary;
  bool equal() const;             // no finding that is a difference
};

Result compare_listings(std::string_view old_text, std::string_view new_text, const Options& options = {});

// The column-location rulers of matrix printouts, which the comparison ignores as layout: each
// "--- COLUMN LOCATIONS ---" caption and the lines of column numbers 1, 2, 3, ... right above
// or below it (blank lines between allowed), in line order.
struct PrintedLine {
  int line = 0;  // 1-based
  std::string text;
};
std::vector<PrintedLine> column_ruler_lines(std::string_view text);

}  // namespace dynalist::compare
