// IGEN=0: the component's matrices straight from namelist COMPO (+ UPDATE when NEWDAT=1).
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "dynalist/core/format.hpp"
#include "dynalist/core/limits.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/model/direct_update.hpp"

namespace dynalist::model {
namespace {

std::string term(const std::string& name, long i, long j) {
  return name + "(" + std::to_string(i) + "," + std::to_string(j) + ")";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const deck::ArrayValue* find_array(const deck::GroupValues& g, const std::string& name) {
  auto it = g.arrays().find(name);
  return it == g.arrays().end() ? nullptr : &it->second;
}

// A non-finite element (e.g. 1E999 on a card) is an input error at that element.
void check_finite(const deck::GroupValues& g, const std::string& name) {
  if (const deck::ArrayValue* a = find_array(g, name))
    for (const auto& [ij, e] : a->elements)
      if (!std::isfinite(e.value))
        throw InputError(e.loc, term(name, ij.first, ij.second) + " is not a finite number");
}

void check_inside(const deck::GroupValues& g, const std::string& name, long rows, long cols,
                  const std::string& size_text) {
  if (auto out = g.outside(name, rows, cols))
    throw InputError(out->second, term(name, out->first.first, out->first.second) + " is outside " + name + "(" +
                                      size_text + ")");
}

long checked_count(const deck::GroupValues& g, const std::string& name, long min_value, const SizeLimits& limits) {
  double v = g.real(name);
  if (!std::isfinite(v) || v != std::trunc(v))
    throw InputError(g.loc_of(name), name + " = " + num(v) + " is not a whole number");
  long n = g.integer(name);
  if (n < min_value)
    throw InputError(g.loc_of(name), name + " = " + std::to_string(n) + " must be at least " + std::to_string(min_value));
  if (n > limits.max_dimension)
    throw InputError(g.loc_of(name), name + " = " + std::to_string(n) + " exceeds the size guard of " +
                                         std::to_string(limits.max_dimension));
  return n;
}

}  // namespace

SymmetryFlags read_symmetry_flags(const deck::GroupValues& compo, Diagnostics& diags) {
  auto flag = [&](const char* name) {
    long v = compo.integer(name);
    if (v != 0 && v != 1) diags.warn(compo.loc_of(name), std::string(name) + " = " + std::to_string(v) +
                                                              " is neither 0 nor 1; the matrix is read as given");
    return v == 1;
  };
  SymmetryFlags s;
  s.mass = flag("ISYMM");
  s.damping = flag("ISYMC");
  s.stiffness = flag("ISYMK");
  return s;
}

void mirror_upper(Mat& m, const deck::GroupValues& group, const std::string& name, const std::string& flag,
                  Diagnostics& diags) {
  if (const deck::ArrayValue* a = find_array(group, name))
    for (const auto& [ij, e] : a->elements) {
      auto [i, j] = ij;
      if (i <= j || i > m.rows() || j > m.cols()) continue;
      diags.warn(e.loc, term(name, i, j) + " is in the lower triangle while " + flag +
                            "=1: it is ignored and " + term(name, j, i) + " = " + num(m(j - 1, i - 1)) + " is used");
    }
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < i && j < m.cols(); ++j) m(i, j) = m(j, i);
}

void apply_update(ComponentModel& c, const deck::GroupValues& update, const SymmetryFlags& sym, Diagnostics& diags) {
  struct Target {
    const char* name;
    char code;
    Mat* m;
    bool symmetric;
    const char* flag;
  };
  const Target targets[] = {{"AMASS", 'M', &c.mass, sym.mass, "ISYMM"},
                            {"DAMP", 'C', &c.damping, sym.damping, "ISYMC"},
                            {"STIFF", 'K', &c.stiffness, sym.stiffness, "ISYMK"},
                            {"PHI", 'P', &c.phi, false, ""}};
  const std::string order = "NCON+NFREE = " + std::to_string(c.n());
  for (const Target& t : targets) {
    const std::string name = t.name;
    check_finite(update, name);
    check_inside(update, name, t.m->rows(), t.m->cols(),
                 t.code == 'P' ? "NU, NCON+NFREE = " + std::to_string(c.nu) + ", " + std::to_string(c.n())
                               : order + ", " + order);
    const deck::ArrayValue* a = find_array(update, name);
    if (!a) continue;
    for (const auto& [ij, e] : a->elements) {
      auto [i, j] = ij;
      if (t.symmetric && i > j) {
        diags.warn(e.loc, term(name, i, j) + " is in the lower triangle while " + std::string(t.flag) +
                              "=1: update " + term(name, j, i) + " instead; this term is ignored");
        continue;
      }
      const double value = e.value;  // clang < 16 cannot capture a structured binding
      auto set = [&](long r, long col) {
        double& ref = (*t.m)(r - 1, col - 1);
        c.updates.push_back({t.code, static_cast<int>(r), static_cast<int>(col), ref, value});
        ref = value;
      };
      set(i, j);
      if (t.symmetric && i != j) set(j, i);
    }
  }
}

namespace {

// Where an AMASS term came from: UPDATE's card when it replaced it, else COMPO's (either triangle
// when ISYMM mirrored it).
SourceLoc mass_term_loc(const deck::GroupValues& compo, const deck::GroupValues* update, long i, long j) {
  for (const deck::GroupValues* g : {update, &compo}) {
    if (!g) continue;
    if (const deck::ArrayValue* a = find_array(*g, "AMASS"))
      for (const auto& ij : {std::pair{i, j}, std::pair{j, i}})
        if (auto it = a->elements.find(ij); it != a->elements.end()) return it->second.loc;
  }
  return compo.has("AMASS") ? compo.loc_of("AMASS") : compo.loc();
}

}  // namespace

double read_component_name(const deck::GroupValues& compo) {
  const double name = compo.real("COMNAM");
  const SourceLoc loc = compo.loc_of("COMNAM");
  if (!std::isfinite(name)) throw InputError(loc, "COMNAM is not a finite number");
  check_component_name(name, loc, "COMNAM");
  return name;
}

void check_component_name(double name, const SourceLoc& loc, const std::string& what) {
  const std::string given = what + " = " + format_double("%.15g", name);
  // F6.2 holds -99.99 .. 999.99: in hundredths, -9999 .. 99999 after rounding (NaN is outside).
  const double hundredths = name * 100.0;
  if (!(hundredths > -9999.5 && hundredths < 99999.5))
    throw InputError(loc, given + " is outside the component name format F6.2 (-99.99 to 999.99): it would print as ******");
  // A name typed with two decimals is within the rounding of reading it and scaling by 100
  // (about DBL_EPSILON x its hundredths) of a whole number of hundredths; 2 DBL_EPSILON allows both.
  const double k = std::nearbyint(hundredths);
  if (std::abs(hundredths - k) > 2 * DBL_EPSILON * std::abs(k))
    throw InputError(loc, given + " has more than two decimals: it prints as " + component_name(name) +
                              " (F6.2), and names are told apart by those two decimals");
}

ComponentModel build_direct(const deck::GroupValues& compo, const deck::GroupValues* update, Diagnostics& diags,
                            const SizeLimits& limits) {
  ComponentModel c;
  c.name = read_component_name(compo);
  c.nu = static_cast<int>(checked_count(compo, "NU", 1, limits));
  c.ncon = static_cast<int>(checked_count(compo, "NCON", 0, limits));
  c.nfree = static_cast<int>(checked_count(compo, "NFREE", 0, limits));
  const long n = static_cast<long>(c.ncon) + c.nfree;
  if (n < 1)
    throw InputError(compo.has("NFREE") ? compo.loc_of("NFREE") : compo.loc_of("NCON"),
                     "the component has no p-coordinates: NCON+NFREE must be at least 1");
  if (n > limits.max_dimension)
    throw InputError(compo.loc_of("NFREE"), "NCON+NFREE = " + std::to_string(n) + " exceeds the size guard of " +
                                                std::to_string(limits.max_dimension));

  const std::string order = "NCON+NFREE = " + std::to_string(n);
  for (const char* name : {"AMASS", "DAMP", "STIFF"}) {
    check_finite(compo, name);
    check_inside(compo, name, n, n, order + ", " + order);
  }
  check_finite(compo, "PHI");
  check_inside(compo, "PHI", c.nu, n, "NU, NCON+NFREE = " + std::to_string(c.nu) + ", " + std::to_string(n));

  c.mass = compo.matrix("AMASS", n, n);
  c.damping = compo.matrix("DAMP", n, n);
  c.stiffness = compo.matrix("STIFF", n, n);
  c.phi = compo.matrix("PHI", c.nu, n);

  const SymmetryFlags sym = read_symmetry_flags(compo, diags);
  if (sym.mass) mirror_upper(c.mass, compo, "AMASS", "ISYMM", diags);
  if (sym.damping) mirror_upper(c.damping, compo, "DAMP", "ISYMC", diags);
  if (sym.stiffness) mirror_upper(c.stiffness, compo, "STIFF", "ISYMK", diags);

  const long newdat = compo.integer("NEWDAT");
  if (newdat == 1) {
    if (!update) throw InputError(compo.loc_of("NEWDAT"), "NEWDAT=1 but no namelist UPDATE follows COMPO");
    apply_update(c, *update, sym, diags);
  } else if (update) {
    diags.warn(update->loc(), "namelist UPDATE is ignored because NEWDAT is not 1 in COMPO");
  }
  if (const auto bad = mass_scale_problem(c))
    throw InputError(mass_term_loc(compo, newdat == 1 ? update : nullptr, bad->row, bad->col),
                     mass_scale_message(*bad));
  return c;
}

}  // namespace dynalist::model
