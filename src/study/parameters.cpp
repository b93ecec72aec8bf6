// Parameter names of a study and how each one reaches the deck records (parameters.hpp).
#include "dynalist/study/parameters.hpp"

#include <array>
#include <cctype>
#include <regex>
#include <stdexcept>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/variables.hpp"

namespace dynalist::study {
namespace {

constexpr std::array<const char*, 4> kWheelsetFields{"gauge", "radius", "cone", "creep"};

double& wheelset_field(deck::WheelsetElement& w, int field) {
  switch (field) {
    case 0: return w.gauge;
    case 1: return w.radius;
    case 2: return w.cone_angle;
    default: return w.creep;
  }
}

// The wheelset cards after SHAKE: the same four fields (they make the force FORC0).
double& wheelset_field(deck::WheelsetForceCard& w, int field) {
  switch (field) {
    case 0: return w.gauge;
    case 1: return w.radius;
    case 2: return w.cone_angle;
    default: return w.creep;
  }
}

deck::WheelsetElement& wheelset_of(deck::Case& c, int index) {
  if (c.comgen) return c.comgen->wheelsets.at(static_cast<std::size_t>(index));
  return c.train.value().wheelset;
}

Parameter wheelset_parameter(const std::string& prefix, std::size_t ci, std::size_t w, int f, double value) {
  Parameter p;
  p.kind = Parameter::Kind::wheelset;
  p.case_index = static_cast<int>(ci);
  p.wheelset = static_cast<int>(w);
  p.field = f;
  p.name = prefix + "wheelset " + std::to_string(w + 1) + " " + kWheelsetFields[static_cast<std::size_t>(f)];
  p.value = value;
  return p;
}

// Real namelist variables that hold component names (F6.2 identifiers), not quantities.
bool is_name_variable(std::string_view v) { return v == "COMNAM" || v == "PRENAM" || v == "DELETE"; }

std::string subscripts(const deck::VarSpec& spec, long i, long j) {
  if (spec.dims.empty()) return "";
  if (spec.dims.size() == 1) return "(" + std::to_string(i) + ")";
  return "(" + std::to_string(i) + "," + std::to_string(j) + ")";
}

// The case's namelist groups: START, the paired group, UPDATE.
std::vector<deck::GroupValues*> groups_of(deck::Case& c) {
  std::vector<deck::GroupValues*> g{&c.start};
  if (c.group) g.push_back(&*c.group);
  if (c.update) g.push_back(&*c.update);
  return g;
}

deck::GroupValues* group_named(deck::Case& c, const std::string& name) {
  for (deck::GroupValues* g : groups_of(c))
    if (g->group() == name) return g;
  return nullptr;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// "case C GROUP VAR", "case C GROUP VAR(I)", "case C GROUP VAR(I,J)": a real element of a group
// the case has, whether or not the deck assigns it.
bool unassigned_namelist(std::vector<deck::Case>& cases, const std::string& name, Parameter& out) {
  static const std::regex form(R"(case (\d+) ([A-Za-z]+) ([A-Za-z][A-Za-z0-9]*)(?:\((\d+)(?:,(\d+))?\))?)");
  std::smatch m;
  if (!std::regex_match(name, m, form)) return false;
  const long ci = std::stol(m[1].str()) - 1;
  if (ci < 0 || ci >= static_cast<long>(cases.size())) return false;
  deck::Case& c = cases[static_cast<std::size_t>(ci)];
  const std::string group = upper(m[2].str()), variable = upper(m[3].str());
  deck::GroupValues* g = group_named(c, group);
  const deck::VarSpec* spec = deck::find_variable(group, variable);
  if (!g || !spec || spec->type != deck::VarType::real || is_name_variable(variable)) return false;
  const std::size_t given = m[5].matched ? 2 : m[4].matched ? 1 : 0;
  if (given != spec->dims.size()) return false;
  out.kind = Parameter::Kind::namelist;
  out.case_index = static_cast<int>(ci);
  out.group = group;
  out.variable = variable;
  out.i = m[4].matched ? std::stol(m[4].str()) : 1;
  out.j = m[5].matched ? std::stol(m[5].str()) : 1;
  if (out.i < 1 || out.j < 1) return false;
  out.name = "case " + std::to_string(ci + 1) + " " + group + " " + variable + subscripts(*spec, out.i, out.j);
  out.value = g->real(variable, out.i, out.j);
  return true;
}

}  // namespace

bool matches(const std::string& pattern, const std::string& name) {
  std::size_t p = 0, n = 0;
  while (p < pattern.size()) {
    if (pattern[p] == '*') {
      const std::size_t start = n;
      while (n < name.size() && std::isdigit(static_cast<unsigned char>(name[n]))) ++n;
      if (n == start) return false;
      ++p;
    } else {
      if (n >= name.size() || name[n] != pattern[p]) return false;
      ++p;
      ++n;
    }
  }
  return n == name.size();
}

std::vector<Parameter> deck_parameters(const std::vector<deck::Case>& cases) {
  std::vector<Parameter> out;
  const std::vector<request::DeckParameter> records = request::deck_parameters(cases);
  std::vector<deck::Case> scratch = cases;  // group lookups hand out mutable pointers
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const deck::Case& c = cases[ci];
    const std::string prefix = "case " + std::to_string(ci + 1) + " ";
    for (const auto& r : records) {
      if (r.case_index != static_cast<int>(ci)) continue;
      Parameter p;
      p.name = r.name;
      p.value = r.value;
      p.record = r;
      p.case_index = r.case_index;
      out.push_back(std::move(p));
    }
    if (c.ntype == 1) {
      std::vector<deck::WheelsetElement> wheelsets;
      if (c.comgen) wheelsets = c.comgen->wheelsets;
      else if (c.train) wheelsets.push_back(c.train->wheelset);
      for (std::size_t w = 0; w < wheelsets.size(); ++w)
        for (int f = 0; f < 4; ++f) out.push_back(wheelset_parameter(prefix, ci, w, f, wheelset_field(wheelsets[w], f)));
    } else if (c.ntype == 4) {
      // A lag-only card (velocity and distance alone) makes no force: nothing to vary.
      std::vector<deck::WheelsetForceCard> cards = c.wheelsets;
      for (std::size_t w = 0; w < cards.size(); ++w)
        if (!cards[w].lag_only)
          for (int f = 0; f < 4; ++f) out.push_back(wheelset_parameter(prefix, ci, w, f, wheelset_field(cards[w], f)));
    }
    for (const deck::GroupValues* g : groups_of(scratch[ci]))
      for (const auto& [variable, array] : g->arrays()) {
        if (!array.spec || array.spec->type != deck::VarType::real || is_name_variable(variable)) continue;
        for (const auto& [ij, element] : array.elements) {
          Parameter p;
          p.kind = Parameter::Kind::namelist;
          p.case_index = static_cast<int>(ci);
          p.group = g->group();
          p.variable = variable;
          p.i = ij.first;
          p.j = ij.second;
          p.name = prefix + p.group + " " + variable + subscripts(*array.spec, p.i, p.j);
          p.value = element.value;
          out.push_back(std::move(p));
        }
      }
  }
  return out;
}

std::vector<Parameter> resolve(const std::vector<deck::Case>& cases, const std::string& name, const SourceLoc& where) {
  const std::vector<Parameter> all = deck_parameters(cases);
  std::vector<Parameter> out;
  for (const Parameter& p : all)
    if (matches(name, p.name)) out.push_back(p);
  if (out.empty() && name.find('*') == std::string::npos) {
    std::vector<deck::Case> scratch = cases;
    Parameter p;
    if (unassigned_namelist(scratch, name, p)) out.push_back(std::move(p));
  }
  if (out.empty()) {
    std::string list;
    for (const Parameter& p : all) list += "\n  " + p.name;
    throw InputError(where, "the deck has no parameter '" + name + "'; its parameters are:" + list);
  }
  return out;
}

void apply(std::vector<deck::Case>& cases, const Parameter& p, double value) {
  deck::Case& c = cases.at(static_cast<std::size_t>(p.case_index));
  switch (p.kind) {
    case Parameter::Kind::record:
      request::parameter_ref(cases, p.record) = value;
      return;
    case Parameter::Kind::wheelset:
      if (c.ntype == 4) wheelset_field(c.wheelsets.at(static_cast<std::size_t>(p.wheelset)), p.field) = value;
      else wheelset_field(wheelset_of(c, p.wheelset), p.field) = value;
      return;
    case Parameter::Kind::namelist: {
      deck::GroupValues* g = group_named(c, p.group);
      const deck::VarSpec* spec = deck::find_variable(p.group, p.variable);
      if (!g || !spec) throw std::logic_error("apply: a namelist parameter resolve() did not make");
      deck::Element& e = g->array(*spec).elements[{p.i, p.j}];
      if (e.loc.deck.empty()) e.loc = g->loc();
      e.value = value;
      return;
    }
  }
}

}  // namespace dynalist::study
