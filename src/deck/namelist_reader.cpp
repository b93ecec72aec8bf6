// Namelist groups: parse the assignments of one group, then resolve them at its end so that
// sequential matrix fill uses the group's own sizes (Section 3.1, Sample Problem 4).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cmath>
#include <map>

#include "dynalist/deck/namelist.hpp"
#include "namelist_lexer.hpp"

namespace dynalist::deck {

namespace {

using detail::Lexer;
using detail::Tok;
using detail::Token;

struct RawValue {
  double value = 0.0;
  bool integer = false;
  bool null = false;  // `,,` leaves the element as it was but moves on
  long repeat = 1;
  SourceLoc loc;
};

struct RawAssignment {
  const VarSpec* spec = nullptr;
  SourceLoc name_loc;
  std::vector<long> subs;
  std::vector<SourceLoc> sub_locs;
  std::vector<RawValue> values;
};

std::string group_list() {
  std::string s;
  const auto& g = group_names();
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (k) s += k + 1 == g.size() ? " or " : ", ";
    s += g[k];
  }
  return s;
}

std::string declared_text(const VarSpec& v) {
  std::string s(v.name);
  if (v.dims.empty()) return s;
  s += "(";
  for (std::size_t k = 0; k < v.dims.size(); ++k) s += (k ? "," : "") + std::to_string(v.dims[k].declared);
  return s + ")";
}

std::string subscript_text(const std::string& name, long i, long j, bool two) {
  return name + "(" + std::to_string(i) + (two ? "," + std::to_string(j) : "") + ")";
}

class GroupParser {
 public:
  GroupParser(Lexer& lex, Diagnostics& diags, const NamelistOptions& opt) : lex_(lex), diags_(diags), opt_(opt) {}

  GroupValues parse() {
    const Token start = lex_.next();
    std::string group = start.text;
    if (group == "EDIT") {
      diags_.warn(start.loc, "namelist $EDIT read as $EDITT (the group's name in Section 3.2)");
      group = "EDITT";
    }
    if (!is_group(group))
      throw InputError(start.loc, "unknown namelist group $" + start.text + " (expected " + group_list() + ")");
    group_ = group;
    start_ = start;
    for (;;) {
      const Token t = lex_.next();
      if (t.kind == Tok::comma) continue;  // stray commas are harmless
      if (t.kind == Tok::slash || (t.kind == Tok::dollar && (t.text == "END" || t.text.empty()))) {
        end_ = t;
        break;
      }
      if (t.kind == Tok::end_of_deck)
        throw InputError(lex_.end_loc(), "deck ends inside namelist $" + group_ + " started at card " +
                                             std::to_string(start_.loc.card) + " (no $END)");
      if (t.kind == Tok::dollar)
        throw InputError(t.loc, "namelist $" + group_ + " started at card " + std::to_string(start_.loc.card) +
                                    " is not terminated before " + detail::describe(t) + " (missing $END)");
      if (t.kind != Tok::name)
        throw InputError(t.loc, "expected a variable name in namelist $" + group_ + ", found " + detail::describe(t));
      assignment(t);
    }
    return resolve();
  }

 private:
  void assignment(const Token& name) {
    RawAssignment a;
    a.spec = find_variable(group_, name.text);
    if (!a.spec) throw InputError(name.loc, "unknown variable " + name.text + " in namelist $" + group_);
    a.name_loc = name.loc;
    Token t = lex_.next();
    if (t.kind == Tok::lparen) {
      for (;;) {
        const Token s = lex_.next();
        if (s.kind != Tok::number || !s.integer)
          throw InputError(s.loc, "subscript of " + name.text + " must be an integer, found " + detail::describe(s));
        a.subs.push_back(static_cast<long>(std::clamp(s.value, -1e15, 1e15)));
        a.sub_locs.push_back(s.loc);
        const Token sep = lex_.next();
        if (sep.kind == Tok::rparen) break;
        if (sep.kind == Tok::colon) {
          std::string subs, first;
          for (long v : a.subs) subs += (subs.empty() ? "" : ",") + std::to_string(v);
          throw InputError(sep.loc, "array section " + name.text + "(" + subs + ":) is not supported: name the "
                                    "first element instead, e.g. " + name.text + "(" + subs + ")=");
        }
        if (sep.kind != Tok::comma)
          throw InputError(sep.loc, "expected ',' or ')' in the subscripts of " + name.text + ", found " +
                                        detail::describe(sep));
      }
      if (a.spec->dims.empty())
        throw InputError(a.sub_locs.front(), name.text + " is a scalar and takes no subscripts");
      if (a.subs.size() > a.spec->dims.size())
        throw InputError(a.sub_locs[a.spec->dims.size()],
                         "too many subscripts for " + name.text + " (declared " + declared_text(*a.spec) + ")");
      if (a.subs.size() < a.spec->dims.size())
        throw InputError(a.sub_locs.front(), "too few subscripts for " + name.text + " (declared " +
                                                 declared_text(*a.spec) + ")");
      t = lex_.next();
    }
    if (t.kind != Tok::equals)
      throw InputError(t.loc, "expected '=' after " + name.text + ", found " + detail::describe(t));
    values(a, name.text);
    raw_.push_back(std::move(a));
  }

  // NAN or INF where a value may stand is lexed as a name; it is a value that is not a number.
  static void refuse_non_finite(const Token& t) {
    if (t.kind == Tok::name && detail::spells_non_finite(t.text))
      throw InputError(t.loc, "'" + t.text + "' is not a finite number");
  }

  // value list: v [, v]... where v is number | n*number | n* | (empty between commas)
  void values(RawAssignment& a, const std::string& name) {
    bool expect_value = true;  // just after '=' or ','
    for (;;) {
      const Token t = lex_.peek();
      if (expect_value) refuse_non_finite(t);
      if (t.kind == Tok::number) {
        lex_.next();
        RawValue v{t.value, t.integer, false, 1, t.loc};
        if (lex_.peek().kind == Tok::star) {
          lex_.next();
          if (!t.integer || t.value < 1)
            throw InputError(t.loc, "repeat count must be a positive integer, found '" + t.text + "'");
          v.repeat = static_cast<long>(std::min(t.value, 1e15));
          const Token r = lex_.peek();
          refuse_non_finite(r);
          if (r.kind == Tok::number) {
            lex_.next();
            v.value = r.value;
            v.integer = r.integer;
          } else {
            v.null = true;  // `3*` : three null values
          }
        }
        a.values.push_back(v);
        expect_value = false;
      } else if (t.kind == Tok::comma) {
        lex_.next();
        if (expect_value && !a.values.empty()) a.values.push_back(RawValue{0, false, true, 1, t.loc});
        else if (expect_value)
          throw InputError(t.loc, "no value given for " + name);
        expect_value = true;
      } else {
        // The next name, a terminator or the end: this list is over.
        if (a.values.empty()) throw InputError(t.loc, "no value given for " + name + ", found " + detail::describe(t));
        return;
      }
    }
  }

  // Last value given in this group to a scalar, else from the sizing group.
  std::optional<std::pair<double, SourceLoc>> scalar_value(std::string_view name) const {
    std::optional<std::pair<double, SourceLoc>> found;
    for (const RawAssignment& a : raw_)
      if (a.spec->name == name && !a.values.empty() && !a.values.back().null)
        found = std::make_pair(a.values.back().value, a.values.back().loc);
    if (!found && opt_.sizes && opt_.sizes->has(std::string(name)))
      found = std::make_pair(opt_.sizes->real(std::string(name)), opt_.sizes->loc_of(std::string(name)));
    return found;
  }

  long leading_dimension(const RawAssignment& a, const GroupValues& done) const {
    const DimSpec& d = a.spec->dims.front();
    double size = d.declared;
    SourceLoc where = a.name_loc;
    if (!d.follows.empty()) {
      double sum = 0, largest = -1;
      std::string_view rest = d.follows;
      while (!rest.empty()) {
        const auto plus = rest.find('+');
        const auto term = rest.substr(0, plus);
        if (auto v = scalar_value(term)) {
          sum += std::trunc(v->first);
          if (v->first > largest) {  // blame the biggest term when the size is absurd
            largest = v->first;
            where = v->second;
          }
        }
        rest = plus == std::string_view::npos ? std::string_view{} : rest.substr(plus + 1);
      }
      follows_sum_ = static_cast<long long>(std::clamp(sum, -1e15, 1e15));  // an absurd size must not overflow
      size = std::max(size, sum);
    }
    if (!d.follows_max.empty()) {
      auto it = done.arrays().find(std::string(d.follows_max));
      if (it != done.arrays().end())
        for (const auto& [ij, e] : it->second.elements)
          if (e.value > size) {
            size = e.value;
            where = e.loc;
          }
    }
    if (size > static_cast<double>(opt_.limits.max_dimension)) {
      const std::string by = !d.follows.empty() ? std::string(d.follows) : std::string(d.follows_max);
      char given[32];  // the size as given: 1e+20 must not go through a long long
      std::snprintf(given, sizeof given, "%.15g", size);
      throw InputError(where, "leading dimension of " + std::string(a.spec->name) + " (" + by + " = " + given +
                                  ") exceeds the size limit " +
                                  std::to_string(opt_.limits.max_dimension));
    }
    return static_cast<long>(size);
  }

  void place(const RawAssignment& a, GroupValues& out) {
    const VarSpec& spec = *a.spec;
    const std::string name(spec.name);
    const bool two = spec.dims.size() == 2;
    ArrayValue& arr = out.array(spec);
    if (arr.elements.empty()) arr.first = a.name_loc;
    long lead = 1;
    if (two) lead = leading_dimension(a, out);
    arr.leading = lead;
    const SizeLimits& lim = opt_.limits;

    long i = a.subs.empty() ? 1 : a.subs[0];
    long j = a.subs.size() > 1 ? a.subs[1] : 1;
    for (std::size_t k = 0; k < a.subs.size(); ++k) {
      if (a.subs[k] < 1)
        throw InputError(a.sub_locs[k], "subscript " + std::to_string(a.subs[k]) + " of " + name +
                                            " is out of range (subscripts start at 1)");
      if (a.subs[k] > lim.max_subscript)
        throw InputError(a.sub_locs[k], "subscript " + std::to_string(a.subs[k]) + " of " + name +
                                            " exceeds the size limit " + std::to_string(lim.max_subscript));
    }
    if (two && i > lead) {
      const DimSpec& d = spec.dims.front();
      std::string why = "the declared " + std::to_string(d.declared);
      if (!d.follows.empty())
        why += " and " + std::string(d.follows) + " = " + std::to_string(follows_sum_);
      if (!d.follows_max.empty()) why += " and the largest " + std::string(d.follows_max);
      if (why != "the declared " + std::to_string(d.declared)) why = "the larger of " + why;
      throw InputError(a.sub_locs[0], "row subscript " + std::to_string(i) + " of " + name +
                                          " is beyond its leading dimension " + std::to_string(lead) + " (" + why +
                                          ")");
    }
    if (spec.dims.empty()) {
      long count = 0;
      for (const RawValue& v : a.values) count += v.repeat;
      if (count > 1) {
        const SourceLoc& second = a.values.size() > 1 ? a.values[1].loc : a.values[0].loc;
        throw InputError(second, name + " is a scalar: only one value can be given");
      }
    }

    // Column-major position of the next element (0-based linear index).
    long long pos = static_cast<long long>(i - 1) + static_cast<long long>(j - 1) * lead;
    for (const RawValue& v : a.values) {
      if (v.repeat > lim.max_array_elements)
        throw InputError(v.loc, "repeat count " + std::to_string(v.repeat) + " for " + name +
                                    " exceeds the size limit " + std::to_string(lim.max_array_elements));
      for (long r = 0; r < v.repeat; ++r, ++pos) {
        // A vector (or scalar) has no leading dimension to wrap at.
        const long ii = two ? static_cast<long>(pos % lead) + 1 : static_cast<long>(pos) + 1;
        const long jj = two ? static_cast<long>(pos / lead) + 1 : 1;
        const long last = two ? jj : ii;
        if (last > lim.max_subscript)
          throw InputError(v.loc, "values for " + name + " run past element " +
                                      subscript_text(name, ii, jj, two) + ", beyond the size limit " +
                                      std::to_string(lim.max_subscript));
        if (v.null) continue;
        double value = v.value;
        if (spec.type == VarType::integer && std::fabs(v.value) > 1e15)
          throw InputError(v.loc, "value " + fmt(v.value) + " is too large for the integer variable " + name);
        if (spec.type == VarType::integer && !v.integer) {
          value = std::trunc(v.value);  // Fortran real -> integer conversion
          if (value != v.value)
            diags_.warn(v.loc, name + " is an integer: " + fmt(v.value) + " truncated to " + fmt(value));
        }
        if (spec.dims.empty()) {
          arr.elements[{1, 1}] = Element{value, v.loc};
        } else {
          arr.elements[{ii, jj}] = Element{value, v.loc};
        }
        if (static_cast<long>(arr.elements.size()) > lim.max_array_elements)
          throw InputError(v.loc, "too many elements for " + name + " (size limit " +
                                      std::to_string(lim.max_array_elements) + ")");
      }
    }
  }

  static std::string fmt(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
  }

  GroupValues resolve() {
    GroupValues out(group_, start_.loc);
    // Arrays sized by another array's values (MODES by NMODE2) go last.
    for (int pass = 0; pass < 2; ++pass)
      for (const RawAssignment& a : raw_) {
        const bool late = !a.spec->dims.empty() && !a.spec->dims.front().follows_max.empty();
        if (late == (pass == 1)) place(a, out);
      }
    return out;
  }

  Lexer& lex_;
  Diagnostics& diags_;
  const NamelistOptions& opt_;
  std::string group_;
  Token start_, end_;
  std::vector<RawAssignment> raw_;
  mutable long long follows_sum_ = 0;  // the `follows` size last computed, for messages

 public:
  const Token& end_token() const { return end_; }
};

}  // namespace

std::optional<NamelistStart> namelist_start(const Card& card) {
  const auto first = card.text.find_first_not_of(' ');
  if (first == std::string::npos) return std::nullopt;
  const char c = card.text[first];
  if (c != '$' && c != '&') return std::nullopt;
  std::string name;
  for (std::size_t k = first + 1; k < card.text.size() && std::isalnum(static_cast<unsigned char>(card.text[k])); ++k)
    name += static_cast<char>(std::toupper(static_cast<unsigned char>(card.text[k])));
  if (name.empty() || name == "END") return std::nullopt;
  return NamelistStart{name, static_cast<int>(first) + 1};
}

GroupValues read_namelist(const std::vector<Card>& cards, std::size_t& index, const std::string& deck_name,
                          Diagnostics& diags, const NamelistOptions& options) {
  Lexer lex(cards, index, deck_name, diags);
  GroupParser parser(lex, diags, options);
  GroupValues g = parser.parse();
  // The 1976 reader started each group on a new card: the rest of the terminator's card is unread.
  const std::size_t end_card = lex.card_index();
  const Card& c = cards[end_card];
  const auto after = static_cast<std::size_t>(lex.column_after_last() - 1);
  const auto rest = c.text.find_first_not_of(' ', after);
  if (rest != std::string::npos && c.text[rest] != '!')
    diags.warn(SourceLoc{deck_name, c.number, static_cast<int>(rest) + 1},
               "text after the end of namelist $" + g.group() + " ignored");
  index = end_card + 1;
  return g;
}

std::vector<GroupValues> read_namelists(const std::string& text, const std::string& deck_name, Diagnostics& diags,
                                        const NamelistOptions& options) {
  const std::vector<Card> cards = split_cards(text, deck_name, diags);
  std::vector<GroupValues> groups;
  std::size_t index = 0;
  while (index < cards.size()) {
    if (cards[index].text.find_first_not_of(' ') == std::string::npos) {
      ++index;
      continue;
    }
    if (!namelist_start(cards[index]))
      throw InputError(SourceLoc{deck_name, cards[index].number,
                                 static_cast<int>(cards[index].text.find_first_not_of(' ')) + 1},
                       "card " + std::to_string(cards[index].number) + " is not the start of a namelist group");
    groups.push_back(read_namelist(cards, index, deck_name, diags, options));
  }
  return groups;
}

}  // namespace dynalist::deck
