// Listing comparison: tolerant number reading, line roles, heading alignment, row matching.
#include "dynalist/compare/listing_compare.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace dynalist::compare {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
char to_upper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }
bool is_alnum(char c) { return is_digit(c) || (to_upper(c) >= 'A' && to_upper(c) <= 'Z'); }

enum class Kind { word, number, unreadable, equals };

struct Token {
  Kind kind = Kind::word;
  std::string text;  // as printed (words upper-cased, trailing '.' and ':' dropped)
  int col = 0, end = 0;  // columns, tabs expanded to multiples of 8
  PrintedNumber num;
};

// A run of characters that is not a number but is meant to be one: it holds '?' (an illegible
// digit marked by the typist), or starts like a number and is mostly digits, points and signs.
bool looks_numeric(std::string_view t) {
  if (t.find('?') != std::string_view::npos) return true;
  const char c = t.front();
  if (!(is_digit(c) || c == '.' || c == '+' || c == '-')) return false;
  std::size_t numeric = 0;
  bool digit = false;
  for (char ch : t) {
    numeric += is_digit(ch) || ch == '.' || ch == '+' || ch == '-';
    digit = digit || is_digit(ch);
  }
  return digit && 2 * numeric > t.size();
}

Token make_token(std::string_view raw, int col, int end) {
  Token t;
  t.col = col;
  t.end = end;
  if (auto n = read_number(raw)) {
    t.kind = Kind::number;
    t.num = *n;
    t.text = std::string(raw);
    return t;
  }
  if (looks_numeric(raw)) {
    t.kind = Kind::unreadable;
    t.text = std::string(raw);
    return t;
  }
  while (!raw.empty() && (raw.back() == '.' || raw.back() == ':' || raw.back() == ';')) raw.remove_suffix(1);
  t.kind = Kind::word;
  for (char c : raw) t.text.push_back(to_upper(c));
  return t;
}

// Splits at blanks, tabs, commas and parentheses; '=' is a token of its own. Runs without a
// letter or digit (underlines, "***") are dropped.
std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> out;
  std::string cur;
  int col = 0, start = 0;
  auto flush = [&] {
    if (!cur.empty() && (std::any_of(cur.begin(), cur.end(), is_alnum) || cur.find('?') != std::string::npos)) out.push_back(make_token(cur, start, col));
    cur.clear();
  };
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == '(' || c == ')' || c == '=') {
      flush();
      if (c == '=') out.push_back({Kind::equals, "=", col, col + 1, {}});
      col = c == '\t' ? (col / 8 + 1) * 8 : col + 1;
    } else {
      if (cur.empty()) start = col;
      cur.push_back(c);
      ++col;
    }
  }
  flush();
  return out;
}

// Words of a column header with their columns, split at blanks only, for naming columns.
struct HeaderWord {
  std::string text;
  int col = 0, end = 0;
};
std::vector<HeaderWord> header_words(std::string_view line) {
  std::vector<HeaderWord> out;
  int col = 0;
  for (char c : line) {
    if (c == ' ' || c == '\t') {
      col = c == '\t' ? (col / 8 + 1) * 8 : col + 1;
      continue;
    }
    if (out.empty() || out.back().end != col) out.push_back({{}, col, col});
    out.back().text.push_back(c);
    out.back().end = ++col;
  }
  return out;
}

enum class Role { blank, skipped, heading, column_header, data };

struct Line {
  int number = 0;
  std::string raw;
  std::vector<Token> tokens;
  Role role = Role::blank;
};

struct Value {
  const Token* token;
  int line;       // 1-based
  bool first_line;  // on the row's first line (column names apply)
};

struct Row {
  std::string key, label;  // key "ROW 3", "#3", "@3"; label "ROW 3", "row 3"
  int line = 0;
  std::vector<Value> values;
};

struct Heading {
  std::string key;
  std::string section;  // the banner this heading belongs to, for messages
  const Line* line = nullptr;  // nullptr: the rows before the first heading
  const Line* column_header = nullptr;
  std::vector<Value> values;
  std::vector<Row> rows;
};

std::string collapse(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
    } else {
      out.push_back(to_upper(c));
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// "EIGENVALUE NO. 1 = (-8.15784E-01, ...)" -> "EIGENVALUE NO. 1"
std::string section_name(std::string_view raw) {
  std::string s = collapse(raw.substr(0, std::min(raw.find('='), raw.size())));
  while (!s.empty() && (s.back() == ' ' || s.back() == '.' || s.back() == ':')) s.pop_back();
  std::size_t first = 0;
  while (first < s.size() && (s[first] == '*' || s[first] == ' ')) ++first;
  s = s.substr(first);
  while (!s.empty() && (s.back() == '*' || s.back() == ' ')) s.pop_back();
  if (const auto paren = s.find(" ("); s.size() > 70 && paren != std::string::npos && paren > 0) s = s.substr(0, paren);
  if (s.size() > 70) s = s.substr(0, 67) + "...";
  return s;
}

std::string whole_text(double v) { return std::to_string(static_cast<long long>(v)); }

// The title card as echoed: the text after card number 1 of the card-echo header.
std::string echoed_title(const std::vector<Line>& lines) {
  for (const Line& l : lines)
    if (l.role == Role::skipped && !l.tokens.empty() && l.tokens[0].kind == Kind::number && l.tokens[0].num.whole &&
        l.tokens[0].num.value == 1) {
      const auto at = l.raw.find('1');
      return collapse(std::string_view(l.raw).substr(at + 1));
    }
  return {};
}

struct Listing {
  std::vector<Line> lines;
  std::vector<Heading> headings;
};

void split_lines(std::string_view text, std::vector<Line>& lines) {
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    Line l;
    l.number = ++number;
    for (char c : text.substr(pos, nl - pos))
      if (c != '\f' && c != '\r') l.raw.push_back(c);
    l.tokens = tokenize(l.raw);
    lines.push_back(std::move(l));
    pos = nl + 1;
  }
}

// Marks the card-echo header (from its banner to the first blank line) as skipped.
void mark_card_echo(std::vector<Line>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (collapse(lines[i].raw).find("PROGRAM CARD INPUT") == std::string::npos) continue;
    for (; i < lines.size() && !lines[i].tokens.empty(); ++i) lines[i].role = Role::skipped;
  }
}

bool is_ruler_caption(const Line& l) {
  const auto& t = l.tokens;
  return t.size() == 2 && t[0].kind == Kind::word && t[0].text == "COLUMN" && t[1].kind == Kind::word &&
         t[1].text == "LOCATIONS";
}

bool only_whole_numbers(const Line& l) {
  return !l.tokens.empty() && std::all_of(l.tokens.begin(), l.tokens.end(), [](const Token& t) {
           return t.kind == Kind::number && t.num.whole;
         });
}

// Marks the column-location rulers of matrix printouts as skipped: each "COLUMN LOCATIONS"
// caption, and the lines of column numbers right above or below it (blank lines between
// allowed), when together they count 1, 2, 3, ... They locate columns and hold no results; an
// old printout's ruler need not be as wide as the matrix (Appendix C's run to 20 whatever the
// matrix), so comparing them would only report layout.
void mark_column_rulers(std::vector<Line>& lines) {
  const auto n = static_cast<std::ptrdiff_t>(lines.size());
  for (std::ptrdiff_t c = 0; c < n; ++c) {
    if (lines[c].role == Role::skipped || !is_ruler_caption(lines[c])) continue;
    lines[c].role = Role::skipped;
    for (const std::ptrdiff_t step : {-1, 1}) {
      std::ptrdiff_t i = c + step;
      while (i >= 0 && i < n && lines[i].tokens.empty()) i += step;
      const std::ptrdiff_t start = i;
      while (i >= 0 && i < n && lines[i].role != Role::skipped && only_whole_numbers(lines[i])) i += step;
      if (i == start) continue;  // no line of numbers
      const std::ptrdiff_t lo = std::min(start, i - step), hi = std::max(start, i - step);  // in reading order
      double expected = 1;
      bool counts = true;
      for (std::ptrdiff_t k = lo; k <= hi && counts; ++k)
        for (const Token& t : lines[k].tokens) counts = counts && t.num.value == expected++;
      if (!counts) continue;
      for (std::ptrdiff_t k = lo; k <= hi; ++k) lines[k].role = Role::skipped;
    }
  }
}

bool is_data(const Line& l) {
  const auto& t = l.tokens;
  if (t[0].kind == Kind::number || t[0].kind == Kind::unreadable) return true;
  const auto words = std::count_if(t.begin(), t.end(), [](const Token& k) { return k.kind == Kind::word; });
  return t[0].kind == Kind::word && words == 1 && t.size() >= 2 && t[1].kind == Kind::number && t[1].num.whole;
}

void assign_roles(std::vector<Line>& lines, const std::vector<std::string>& titles) {
  for (Line& l : lines) {
    if (l.role == Role::skipped) continue;
    if (l.tokens.empty()) {
      l.role = Role::blank;
    } else if (std::find(titles.begin(), titles.end(), collapse(l.raw)) != titles.end()) {
      l.role = Role::skipped;
    } else {
      l.role = is_data(l) ? Role::data : Role::heading;
    }
  }
  // A heading without numbers directly above a row that starts with a number names columns;
  // so does one directly above such a header, unless a blank line precedes it (then it is the
  // banner of the table: "SPRING AND DAMPER ELEMENTS" over two header lines).
  for (std::size_t i = lines.size(); i-- > 0;) {
    Line& l = lines[i];
    if (l.role != Role::heading || i + 1 >= lines.size()) continue;
    if (std::any_of(l.tokens.begin(), l.tokens.end(), [](const Token& t) { return t.kind != Kind::word; })) continue;
    const Line& next = lines[i + 1];
    const bool above_row = next.role == Role::data && next.tokens[0].kind != Kind::word;
    const bool above_header = next.role == Role::column_header && i > 0 && lines[i - 1].role != Role::blank;
    if (above_row || above_header) l.role = Role::column_header;
  }
}

// Headings own the rows below them; a row that starts with a real number right after a labelled
// row continues it (a matrix row wrapped over several lines).
void build_headings(Listing& L) {
  L.headings.push_back({});
  std::string banner;
  for (const Line& l : L.lines) {
    if (l.role == Role::heading || l.role == Role::column_header) {
      Heading h;
      h.line = &l;
      if (l.role == Role::heading) banner = section_name(l.raw);
      h.section = banner.empty() ? section_name(l.raw) : banner;
      if (l.role == Role::column_header) h.column_header = &l;
      bool after_equals = false;
      for (const Token& t : l.tokens) {
        if (t.kind == Kind::equals) {
          after_equals = true;
        } else if (t.kind == Kind::word) {
          h.key += t.text + ' ';
        } else if (t.kind == Kind::number && t.num.whole && !after_equals) {
          h.key += whole_text(t.num.value) + ' ';
        } else {
          h.values.push_back({&t, l.number, true});
        }
      }
      L.headings.push_back(std::move(h));
      continue;
    }
    if (l.role != Role::data) continue;
    Heading& h = L.headings.back();
    const auto& t = l.tokens;
    std::size_t first_value = 0;
    Row r;
    r.line = l.number;
    if (t[0].kind == Kind::word) {
      r.key = r.label = t[0].text + ' ' + whole_text(t[1].num.value);
      first_value = 2;
    } else if (t[0].kind == Kind::number && t[0].num.whole) {
      r.key = '#' + whole_text(t[0].num.value);
      r.label = "row " + whole_text(t[0].num.value);
      first_value = 1;
    } else if (!h.rows.empty() && h.rows.back().key[0] != '@') {
      for (const Token& k : t) h.rows.back().values.push_back({&k, l.number, false});
      continue;
    } else {
      const auto ordinal = std::count_if(h.rows.begin(), h.rows.end(), [](const Row& x) { return x.key[0] == '@'; }) + 1;
      r.key = '@' + std::to_string(ordinal);
      r.label = "row " + std::to_string(ordinal);
    }
    for (std::size_t k = first_value; k < t.size(); ++k)
      if (t[k].kind != Kind::equals) r.values.push_back({&t[k], l.number, true});
    h.rows.push_back(std::move(r));
  }
}

Listing parse(std::string_view text) {
  Listing L;
  split_lines(text, L.lines);
  mark_card_echo(L.lines);
  mark_column_rulers(L.lines);
  return L;
}

// Longest common subsequence of two key sequences, as matched index pairs. Common ends are
// matched first; the middle by dynamic programming when it is small enough, else greedily
// (each OLD key to its next NEW occurrence, skipped when the key after it occurs sooner).
std::vector<std::pair<std::size_t, std::size_t>> align(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t lo = 0;
  while (lo < a.size() && lo < b.size() && a[lo] == b[lo]) out.emplace_back(lo, lo), ++lo;
  std::size_t ha = a.size(), hb = b.size();
  std::vector<std::pair<std::size_t, std::size_t>> tail;
  while (ha > lo && hb > lo && a[ha - 1] == b[hb - 1]) tail.emplace_back(--ha, --hb);
  const std::size_t n = ha - lo, m = hb - lo;
  if (n > 0 && m > 0 && n * m <= 20'000'000 && std::min(n, m) < 65535) {
    std::vector<std::uint16_t> L((n + 1) * (m + 1), 0);
    auto at = [&](std::size_t i, std::size_t j) -> std::uint16_t& { return L[i * (m + 1) + j]; };
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = m; j-- > 0;)
        at(i, j) = a[lo + i] == b[lo + j] ? static_cast<std::uint16_t>(at(i + 1, j + 1) + 1) : std::max(at(i + 1, j), at(i, j + 1));
    for (std::size_t i = 0, j = 0; i < n && j < m;) {
      if (a[lo + i] == b[lo + j]) {
        out.emplace_back(lo + i, lo + j);
        ++i, ++j;
      } else if (at(i + 1, j) >= at(i, j + 1)) {
        ++i;
      } else {
        ++j;
      }
    }
  } else if (n > 0 && m > 0) {
    std::unordered_map<std::string, std::vector<std::size_t>> where;
    for (std::size_t j = lo; j < hb; ++j) where[b[j]].push_back(j);
    auto next = [&](std::size_t i, std::size_t from) -> std::size_t {
      auto it = where.find(a[i]);
      if (it == where.end()) return hb;
      auto p = std::lower_bound(it->second.begin(), it->second.end(), from);
      return p == it->second.end() ? hb : *p;
    };
    std::size_t from = lo;
    for (std::size_t i = lo; i < ha; ++i) {
      const std::size_t j = next(i, from);
      if (j == hb || (i + 1 < ha && next(i + 1, from) < j)) continue;
      out.emplace_back(i, j);
      from = j + 1;
    }
  }
  out.insert(out.end(), tail.rbegin(), tail.rend());
  return out;
}

class Comparer {
 public:
  Comparer(const Options& o, Result& r) : opt_(o), res_(r) {}

  void headings(const Heading& o, const Heading& n) {
    compare_values(o.values, n.values, o, n, o.section, "", o.line ? o.line->number : 0, n.line ? n.line->number : 0);
    std::unordered_map<std::string, std::vector<std::size_t>> by_key;
    for (std::size_t k = 0; k < n.rows.size(); ++k) by_key[n.rows[k].key].push_back(k);
    std::unordered_map<std::string, std::size_t> used;
    std::vector<bool> matched(n.rows.size(), false);
    for (const Row& r : o.rows) {
      auto it = by_key.find(r.key);
      std::size_t& u = used[r.key];
      if (it == by_key.end() || u >= it->second.size()) {
        ++res_.summary.unmatched_rows;
        res_.findings.push_back({FindingKind::missing_in_new, r.line, 0, o.section, r.label, r.label, ""});
        continue;
      }
      const Row& nr = n.rows[it->second[u]];
      matched[it->second[u]] = true;
      ++u;
      compare_values(r.values, nr.values, o, n, o.section, r.label + "/", r.line, nr.line);
    }
    for (std::size_t k = 0; k < n.rows.size(); ++k) {
      if (matched[k]) continue;
      ++res_.summary.extra_rows;
      if (opt_.complete)
        res_.findings.push_back({FindingKind::extra_in_new, 0, n.rows[k].line, n.section, n.rows[k].label, "", n.rows[k].label});
    }
  }

 private:
  static std::string column_name(const Heading& h, const Value& v) {
    if (!h.column_header || !v.first_line) return {};
    std::string name;
    for (const HeaderWord& w : header_words(h.column_header->raw))
      if (w.col < v.token->end && v.token->col < w.end) name += (name.empty() ? "" : " ") + w.text;
    return name.empty() ? name : " (" + name + ")";
  }

  bool numbers_equal(const PrintedNumber& a, const PrintedNumber& b) const {
    if (a.whole && b.whole) return a.value == b.value;
    const double diff = std::fabs(a.value - b.value);
    if (diff == 0) return true;
    const double scale = std::max(std::fabs(a.value), std::fabs(b.value));
    double tol = 0;
    if (opt_.rtol > 0) {
      tol = opt_.rtol * scale;
    } else if (opt_.digits > 0) {
      tol = 0.5 * std::pow(10.0, std::floor(std::log10(scale)) - (opt_.digits - 1));
    } else {
      const double unit = std::max(a.bare_zero ? 0.0 : a.unit, b.bare_zero ? 0.0 : b.unit);
      tol = opt_.ulps * unit;
    }
    return diff <= tol * (1 + 1e-9);
  }

  void compare_values(const std::vector<Value>& ov, const std::vector<Value>& nv, const Heading& oh, const Heading&,
                      const std::string& section, const std::string& prefix, int old_line, int new_line) {
    const std::string column = prefix.empty() ? "value " : prefix + "column ";
    if (ov.size() != nv.size()) {
      ++res_.summary.text_differences;
      res_.findings.push_back({FindingKind::count, old_line, new_line, section,
                               prefix.empty() ? "values" : prefix.substr(0, prefix.size() - 1),
                               std::to_string(ov.size()) + " values", std::to_string(nv.size()) + " values"});
    }
    for (std::size_t k = 0; k < std::min(ov.size(), nv.size()); ++k) {
      const Token& a = *ov[k].token;
      const Token& b = *nv[k].token;
      if (a.kind == Kind::unreadable || b.kind == Kind::unreadable) continue;  // reported when read
      const std::string place = column + std::to_string(k + 1) + column_name(oh, ov[k]);
      if (a.kind == Kind::number && b.kind == Kind::number) {
        ++res_.summary.compared;
        if (numbers_equal(a.num, b.num)) {
          ++res_.summary.equal;
        } else {
          ++res_.summary.different;
          res_.findings.push_back({FindingKind::number, ov[k].line, nv[k].line, section, place, a.text, b.text});
        }
      } else if (a.kind != b.kind || a.text != b.text) {
        ++res_.summary.text_differences;
        res_.findings.push_back({FindingKind::text, ov[k].line, nv[k].line, section, place, a.text, b.text});
      }
    }
  }

  const Options& opt_;
  Result& res_;
};

void report_unreadable(const Listing& L, bool is_old, Result& res) {
  for (const Heading& h : L.headings) {
    auto each = [&](const std::vector<Value>& vs, const std::string& place) {
      for (const Value& v : vs) {
        if (v.token->kind != Kind::unreadable) continue;
        ++res.summary.unreadable;
        Finding f{FindingKind::unreadable, is_old ? v.line : 0, is_old ? 0 : v.line, h.section, place, "", ""};
        (is_old ? f.old_text : f.new_text) = v.token->text;
        res.findings.push_back(std::move(f));
      }
    };
    each(h.values, "");
    for (const Row& r : h.rows) each(r.values, r.label);
  }
}

}  // namespace

std::optional<PrintedNumber> read_number(std::string_view t) {
  const std::size_t n = t.size();
  std::size_t i = 0;
  std::string mantissa;
  if (i < n && (t[i] == '+' || t[i] == '-')) mantissa.push_back(t[i++]);
  std::size_t digits = 0, fraction = 0;
  while (i < n && is_digit(t[i])) mantissa.push_back(t[i++]), ++digits;
  const bool point = i < n && t[i] == '.';
  if (point) {
    mantissa.push_back(t[i++]);
    while (i < n && is_digit(t[i])) mantissa.push_back(t[i++]), ++fraction;
  }
  if (digits + fraction == 0) return std::nullopt;
  bool exponent_given = false;
  int exponent = 0;
  if (i < n) {
    const char c = to_upper(t[i]);
    if (c == 'E' || c == 'D') {
      ++i;
    } else if (!((c == '+' || c == '-') && point)) {  // 1.047-01: a sign after the mantissa starts the exponent
      return std::nullopt;
    }
    exponent_given = true;
    bool negative = false;
    if (i < n && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
    const std::size_t begin = i;
    while (i < n && is_digit(t[i]) && i - begin < 4) exponent = exponent * 10 + (t[i++] - '0');
    if (i == begin || i != n) return std::nullopt;
    if (negative) exponent = -exponent;
  }
  mantissa += 'e' + std::to_string(exponent);
  PrintedNumber p;
  const auto [end, ec] = std::from_chars(mantissa.data(), mantissa.data() + mantissa.size(), p.value);
  if (ec != std::errc() || end != mantissa.data() + mantissa.size() || !std::isfinite(p.value)) return std::nullopt;
  if (p.value == 0) p.value = 0;  // -0.0 and 0.0 alike
  p.whole = !point && !exponent_given;
  p.unit = std::pow(10.0, exponent - static_cast<int>(fraction));
  p.bare_zero = p.value == 0 && !exponent_given;
  return p;
}

std::vector<PrintedLine> column_ruler_lines(std::string_view text) {
  std::vector<Line> lines;
  split_lines(text, lines);
  mark_card_echo(lines);
  std::vector<bool> echo(lines.size());
  for (std::size_t k = 0; k < lines.size(); ++k) echo[k] = lines[k].role == Role::skipped;
  mark_column_rulers(lines);
  std::vector<PrintedLine> out;
  for (std::size_t k = 0; k < lines.size(); ++k)
    if (lines[k].role == Role::skipped && !echo[k]) out.push_back({lines[k].number, lines[k].raw});
  return out;
}

bool Result::equal() const {
  return std::none_of(findings.begin(), findings.end(), [](const Finding& f) { return f.is_difference(); });
}

Result compare_listings(std::string_view old_text, std::string_view new_text, const Options& options) {
  Listing o = parse(old_text), n = parse(new_text);
  std::vector<std::string> titles;
  for (const Listing* L : {&o, &n})
    if (auto t = echoed_title(L->lines); !t.empty()) titles.push_back(t);
  assign_roles(o.lines, titles);
  assign_roles(n.lines, titles);
  build_headings(o);
  build_headings(n);

  Result res;
  report_unreadable(o, true, res);
  report_unreadable(n, false, res);
  std::vector<std::string> ok, nk;
  for (std::size_t k = 1; k < o.headings.size(); ++k) ok.push_back(o.headings[k].key);
  for (std::size_t k = 1; k < n.headings.size(); ++k) nk.push_back(n.headings[k].key);
  std::vector<bool> old_matched(o.headings.size(), false), new_matched(n.headings.size(), false);
  Comparer cmp(options, res);
  cmp.headings(o.headings[0], n.headings[0]);
  for (auto [i, j] : align(ok, nk)) {
    old_matched[i + 1] = new_matched[j + 1] = true;
    cmp.headings(o.headings[i + 1], n.headings[j + 1]);
  }
  for (std::size_t k = 1; k < o.headings.size(); ++k) {
    if (old_matched[k]) continue;
    ++res.summary.unmatched_sections;
    const Heading& h = o.headings[k];
    res.findings.push_back({FindingKind::missing_in_new, h.line->number, 0, section_name(h.line->raw), "", collapse(h.line->raw), ""});
  }
  for (std::size_t k = 1; k < n.headings.size(); ++k) {
    if (new_matched[k]) continue;
    ++res.summary.extra_sections;
    const Heading& h = n.headings[k];
    if (options.complete)
      res.findings.push_back({FindingKind::extra_in_new, 0, h.line->number, section_name(h.line->raw), "", "", collapse(h.line->raw)});
  }
  std::stable_sort(res.findings.begin(), res.findings.end(), [](const Finding& a, const Finding& b) {
    if ((a.old_line == 0) != (b.old_line == 0)) return b.old_line == 0;
    return a.old_line != 0 ? a.old_line < b.old_line : a.new_line < b.new_line;
  });
  return res;
}

}  // namespace dynalist::compare
