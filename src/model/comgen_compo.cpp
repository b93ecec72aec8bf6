// COMGEN/TRAIN entry points that read namelist COMPO (and UPDATE), then call the builders.
#include <string>

#include "dynalist/model/builders.hpp"
#include "dynalist/model/comgen.hpp"

namespace dynalist::model {
namespace {

SourceLoc first_given(const deck::GroupValues& g, const char* a, const char* b) {
  if (g.has(a)) return g.loc_of(a);
  if (b && g.has(b)) return g.loc_of(b);
  return g.loc();
}

Mat compo_matrix(const deck::GroupValues& compo, const char* name, int n) {
  if (auto out = compo.outside(name, n, n))
    throw InputError(out->second, std::string(name) + "(" + std::to_string(out->first.first) + "," +
                                      std::to_string(out->first.second) + ") is beyond NCON+NFREE = " + std::to_string(n));
  return compo.matrix(name, n, n);
}

// UPDATE replaces single terms of the COMPO matrices (Section 3.7).
void apply_update(const deck::GroupValues& update, const char* name, char tag, Mat& m,
                  std::vector<UpdatedTerm>& updates) {
  auto it = update.arrays().find(name);
  if (it == update.arrays().end()) return;
  for (const auto& [ij, e] : it->second.elements) {
    if (ij.first < 1 || ij.second < 1 || ij.first > m.rows() || ij.second > m.cols())
      throw InputError(e.loc, std::string(name) + "(" + std::to_string(ij.first) + "," + std::to_string(ij.second) +
                                  ") in UPDATE is beyond NCON+NFREE = " + std::to_string(m.rows()));
    double& v = m(ij.first - 1, ij.second - 1);
    updates.push_back({tag, static_cast<int>(ij.first), static_cast<int>(ij.second), v, e.value});
    v = e.value;
  }
}

}  // namespace

GeneratedBase generated_base(const deck::GroupValues& compo, const deck::GroupValues* update,
                             std::vector<UpdatedTerm>& updates) {
  GeneratedBase b;
  b.name = read_component_name(compo);
  b.nu = static_cast<int>(compo.integer("NU"));
  b.ncon = static_cast<int>(compo.integer("NCON"));
  b.nfree = static_cast<int>(compo.integer("NFREE"));
  b.loc = compo.loc();
  b.nu_loc = first_given(compo, "NU", nullptr);
  b.n_loc = first_given(compo, "NCON", "NFREE");
  const int n = b.ncon + b.nfree;
  if (n < 1 || b.ncon < 0 || b.nfree < 0) return b;  // the builders report it
  b.mass = compo_matrix(compo, "AMASS", n);
  b.damping = compo_matrix(compo, "DAMP", n);
  b.stiffness = compo_matrix(compo, "STIFF", n);
  if (update) {
    apply_update(*update, "AMASS", 'M', b.mass, updates);
    apply_update(*update, "DAMP", 'C', b.damping, updates);
    apply_update(*update, "STIFF", 'K', b.stiffness, updates);
  }
  return b;
}

ComgenResult build_comgen(const deck::GroupValues& compo, const deck::ComgenInput& cards,
                          const deck::GroupValues* update, Diagnostics& diags) {
  std::vector<UpdatedTerm> updates;
  const GeneratedBase base = generated_base(compo, update, updates);
  ComgenResult r = build_comgen(base, cards, diags);
  r.model.updates = std::move(updates);
  return r;
}

}  // namespace dynalist::model
