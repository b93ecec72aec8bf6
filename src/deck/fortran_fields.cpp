// Fortran formatted input (Iw, Fw.d, Ew.d, Dw.d, nX, groups) with the 1976 reader's leniency:
// blank fields are zero, blanks inside a field are ignored (BN), Fw.d without a point has d
// implied decimals, and an exponent may be written without its letter ("1.5+03").
#include "dynalist/deck/fortran_fields.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "dynalist/core/error.hpp"

namespace dynalist::deck {

namespace {

struct Edit {
  char kind = 'X';  // I, F (E and D stored as F), X
  int width = 0;
  int decimals = 0;
};

class FormatParser {
 public:
  explicit FormatParser(const std::string& f) : f_(f) {}
  std::vector<Edit> parse() {
    skip_blanks();
    if (!eat('(')) fail("format must start with '('");
    std::vector<Edit> out = list();
    if (!eat(')')) fail("missing ')'");
    skip_blanks();
    if (pos_ != f_.size()) fail("text after the closing ')'");
    return out;
  }

 private:
  std::vector<Edit> list() {
    std::vector<Edit> out;
    for (;;) {
      skip_blanks();
      if (peek() == ')') return out;
      int repeat = number(1);
      skip_blanks();
      if (eat('(')) {
        std::vector<Edit> inner = list();
        if (!eat(')')) fail("missing ')' in group");
        for (int r = 0; r < repeat; ++r) out.insert(out.end(), inner.begin(), inner.end());
      } else {
        const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(peek())));
        ++pos_;
        if (c == 'X') {
          out.push_back(Edit{'X', repeat, 0});
        } else if (c == 'I' || c == 'F' || c == 'E' || c == 'D') {
          Edit e{c == 'I' ? 'I' : 'F', number(0), 0};
          if (e.width <= 0) fail("field width missing");
          if (eat('.')) e.decimals = number(0);
          for (int r = 0; r < repeat; ++r) out.push_back(e);
        } else {
          fail("unknown edit descriptor");
        }
      }
      skip_blanks();
      if (!eat(',')) return out;
    }
  }
  int number(int fallback) {
    if (!std::isdigit(static_cast<unsigned char>(peek()))) return fallback;
    int n = 0;
    while (std::isdigit(static_cast<unsigned char>(peek()))) n = n * 10 + (f_[pos_++] - '0');
    return n;
  }
  char peek() const { return pos_ < f_.size() ? f_[pos_] : '\0'; }
  bool eat(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  void skip_blanks() {
    while (peek() == ' ') ++pos_;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument("bad Fortran format '" + f_ + "': " + why);
  }
  const std::string& f_;
  std::size_t pos_ = 0;
};

std::string without_blanks(const std::string& text) {
  std::string s;
  for (char c : text)
    if (c != ' ') s += c;
  return s;
}

std::string trimmed(const std::string& text) {
  const auto b = text.find_first_not_of(' ');
  if (b == std::string::npos) return "";
  const auto e = text.find_last_not_of(' ');
  return text.substr(b, e - b + 1);
}

std::string columns(std::size_t first, std::size_t last) {  // 1-based, inclusive
  return first == last ? "column " + std::to_string(first)
                       : "columns " + std::to_string(first) + "-" + std::to_string(last);
}

std::string shown(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10G", v == 0.0 ? 0.0 : v);
  return buf;
}

// Non-blank text in the columns no I or F field reads (`read` per column, 0-based).
void warn_unread(const Card& card, const std::vector<bool>& read, const std::string& deck_name,
                 const std::string& card_kind, Diagnostics& diags) {
  const std::size_t n = card.text.size();
  for (std::size_t a = 0; a < n;) {
    if (read[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && !read[b + 1]) ++b;
    const std::string region = card.text.substr(a, b - a + 1);
    const auto p = region.find_first_not_of(' ');
    if (p != std::string::npos) {
      const auto q = region.find_last_not_of(' ');
      diags.warn(SourceLoc{deck_name, card.number, static_cast<int>(a + p) + 1},
                 card_kind + ": '" + region.substr(p, q - p + 1) + "' in " + columns(a + p + 1, a + q + 1) +
                     " is ignored: " + columns(a + 1, b + 1) + (a == b ? " is" : " are") + " not read");
    }
    a = b + 1;
  }
}

// A field with blanks after its first character, read as the 1976 reader did: every such blank a
// zero (leading blanks are insignificant either way). Warns when that gives another value.
void warn_blanks_as_zeros(const Card& card, const Edit& e, std::size_t col, const Field& f, const std::string& name,
                          const std::string& deck_name, const std::string& card_kind, Diagnostics& diags) {
  const std::string text = card.text.substr(col, static_cast<std::size_t>(e.width));
  const auto first = text.find_first_not_of(' ');
  if (first == std::string::npos || text.find(' ', first) == std::string::npos) return;
  std::string zeros = text;
  for (std::size_t k = first; k < zeros.size(); ++k)
    if (zeros[k] == ' ') zeros[k] = '0';
  FieldText old;
  const bool ok = e.kind == 'I' ? read_integer_field(zeros, old) : read_real_field(zeros, e.decimals, old);
  if (ok && old.value == f.value) return;
  const std::string then = ok ? "the 1976 reader read it as " + shown(old.value) + " (blanks as zeros)"
                              : "the 1976 reader (blanks as zeros) could not read it ('" + trimmed(zeros) + "')";
  diags.warn(SourceLoc{deck_name, card.number, static_cast<int>(col + first) + 1},
             card_kind + ": field " + name + " '" + text + "' (" + columns(col + 1, col + text.size()) +
                 ") has blanks inside the number: read as " + shown(f.value) + " (blanks ignored); " + then);
}

}  // namespace

bool read_integer_field(const std::string& text, FieldText& out) {
  const std::string s = without_blanks(text);
  out = FieldText{};
  if (s.empty()) return true;
  std::size_t i = 0;
  bool negative = false;
  if (s[i] == '+' || s[i] == '-') negative = s[i++] == '-';
  if (i == s.size()) return false;
  double v = 0;
  for (; i < s.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    v = v * 10 + (s[i] - '0');
  }
  out.value = negative ? -v : v;
  out.blank = false;
  return true;
}

bool read_real_field(const std::string& text, int implied_decimals, FieldText& out) {
  std::string s = without_blanks(text);
  out = FieldText{};
  if (s.empty()) return true;
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::size_t i = 0;
  bool negative = false;
  if (s[i] == '+' || s[i] == '-') negative = s[i++] == '-';
  std::string digits;  // mantissa digits without the point
  int after_point = 0;
  bool point = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digits += c;
      if (point) ++after_point;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (digits.empty()) return false;
  long exponent = 0;
  if (i < s.size()) {
    if (s[i] == 'E' || s[i] == 'D') ++i;  // "1.5E+03", "1.5D3"; a bare sign also starts one
    else if (s[i] != '+' && s[i] != '-') return false;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    if (i == s.size()) return false;
    for (; i < s.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
      if (exponent < 10000) exponent = exponent * 10 + (s[i] - '0');
    }
    if (eneg) exponent = -exponent;
  }
  const int scale = point ? after_point : implied_decimals;
  // strtod on a canonical string gives the correctly rounded value.
  const std::string canonical = digits + "E" + std::to_string(exponent - scale);
  const double v = std::strtod(canonical.c_str(), nullptr);
  if (!std::isfinite(v)) return false;
  out.value = negative ? -v : v;
  out.blank = false;
  return true;
}

std::vector<Field> decode_fields(const Card& card, const std::string& format, const std::string& deck_name,
                                 const std::vector<std::string>& names, const std::string& card_kind,
                                 Diagnostics* diags) {
  const std::vector<Edit> edits = FormatParser(format).parse();
  std::vector<Field> fields;
  std::vector<bool> read(card.text.size(), false);  // the columns an I or F field reads
  std::size_t col = 0;  // 0-based
  for (const Edit& e : edits) {
    const std::size_t w = static_cast<std::size_t>(e.width);
    if (col + w > card.text.size()) throw std::invalid_argument("format '" + format + "' is wider than a card");
    if (e.kind == 'X') {
      col += w;
      continue;
    }
    const std::string text = card.text.substr(col, w);
    FieldText ft;
    const bool ok = e.kind == 'I' ? read_integer_field(text, ft) : read_real_field(text, e.decimals, ft);
    const std::size_t index = fields.size();
    const std::string name = index < names.size() ? names[index] : std::to_string(index + 1);
    if (!ok) {
      const int first = static_cast<int>(col + text.find_first_not_of(' ')) + 1;
      const std::string what = e.kind == 'I' ? "is not an integer" : "is not a number";
      throw InputError(SourceLoc{deck_name, card.number, first},
                       card_kind + ": field " + name + " " + what + ": '" + trimmed(text) + "'");
    }
    fields.push_back(Field{e.kind, ft.value, ft.blank, static_cast<int>(col) + 1, e.width});
    std::fill(read.begin() + static_cast<std::ptrdiff_t>(col), read.begin() + static_cast<std::ptrdiff_t>(col + w),
              true);
    if (diags) warn_blanks_as_zeros(card, e, col, fields.back(), name, deck_name, card_kind, *diags);
    col += w;
  }
  if (diags) warn_unread(card, read, deck_name, card_kind, *diags);
  return fields;
}

}  // namespace dynalist::deck
