// The namelist variable table of Section 3.2/3.3 and the docs/namelists.md generated from it.
#include "dynalist/deck/variables.hpp"

#include <cstdio>
#include <string>

namespace dynalist::deck {
namespace {

constexpr VarType I = VarType::integer;
constexpr VarType R = VarType::real;

VarSpec scalar(std::string_view g, std::string_view n, VarType t, std::string_view units, std::string_view meaning,
               double def = 0.0) {
  return VarSpec{g, n, t, {}, def, units, meaning};
}
VarSpec vec(std::string_view g, std::string_view n, VarType t, int declared, std::string_view units,
            std::string_view meaning) {
  return VarSpec{g, n, t, {DimSpec{declared, "", ""}}, 0.0, units, meaning};
}
VarSpec mat(std::string_view g, std::string_view n, VarType t, DimSpec rows, int cols, std::string_view units,
            std::string_view meaning) {
  return VarSpec{g, n, t, {rows, DimSpec{cols, "", ""}}, 0.0, units, meaning};
}

std::vector<VarSpec> build_table() {
  std::vector<VarSpec> t;
  // ---- START (values persist through the run) ----
  const std::string_view S = "START";
  t.push_back(scalar(S, "NTYPE", I, "", "segment: 1 component, 2 edit C.D.F., 3 synthesis, 4 response, 5 end of run"));
  t.push_back(scalar(S, "IFOUT", I, "", "1 = print intermediate results"));
  t.push_back(scalar(S, "NEWTAP", I, "", "NTYPE=1: 0 = new C.D.F., 1 = add to the existing C.D.F."));
  t.push_back(scalar(S, "IMATX", I, "", "1 = suppress component/system matrix printout"));
  t.push_back(scalar(S, "IALT", I, "", "1 = print every other eigenvector only"));
  t.push_back(scalar(S, "INOVEC", I, "", "1 = suppress eigenvector printout"));
  t.push_back(scalar(S, "IPLOT", I, "", "1 = make response plots in Segment 4"));
  t.push_back(scalar(S, "SIZE", R, "in", "plot height", 11.0));
  t.push_back(mat(S, "FREQSC", R, DimSpec{2, "", ""}, 100, "", "frequency response plot scale (min, max) per LOOK entry"));
  t.push_back(mat(S, "SINESC", R, DimSpec{2, "", ""}, 100, "", "sinusoidal response plot scale (min, max) per LOOK entry"));
  t.push_back(mat(S, "PSDSC", R, DimSpec{2, "", ""}, 100, "", "PSD response plot scale (min, max) per LOOK entry"));
  t.push_back(mat(S, "PERDSC", R, DimSpec{2, "", ""}, 100, "", "periodic response plot scale (min, max) per LOOK entry"));
  // ---- COMPO (Segment 1) ----
  const std::string_view C = "COMPO";
  const DimSpec order{25, "NCON+NFREE", ""};
  const DimSpec nu{50, "NU", ""};
  t.push_back(scalar(C, "COMNAM", R, "", "component name (F6.2)"));
  t.push_back(scalar(C, "IGEN", I, "", "0 matrices in COMPO, 1 COMGEN cards, 2 TRAIN truck, 3 TRAIN car"));
  t.push_back(scalar(C, "NU", I, "", "number of component u-coordinates"));
  t.push_back(scalar(C, "NCON", I, "", "number of constrained p-coordinates"));
  t.push_back(scalar(C, "NFREE", I, "", "number of free p-coordinates (follow the constrained ones)"));
  t.push_back(scalar(C, "ISYMM", I, "", "1 = AMASS symmetric, upper triangle given"));
  t.push_back(scalar(C, "ISYMC", I, "", "1 = DAMP symmetric, upper triangle given"));
  t.push_back(scalar(C, "ISYMK", I, "", "1 = STIFF symmetric, upper triangle given"));
  t.push_back(mat(C, "AMASS", R, order, 25, "", "component mass matrix, order NCON+NFREE"));
  t.push_back(mat(C, "DAMP", R, order, 25, "", "component damping matrix"));
  t.push_back(mat(C, "STIFF", R, order, 25, "", "component stiffness matrix"));
  t.push_back(mat(C, "PHI", R, nu, 25, "", "u = PHI p, NU rows and NCON+NFREE columns"));
  t.push_back(scalar(C, "NEWDAT", I, "", "1 = namelist UPDATE follows COMPO"));
  // ---- UPDATE (after COMPO when NEWDAT=1; sizes follow that COMPO) ----
  const std::string_view U = "UPDATE";
  t.push_back(mat(U, "AMASS", R, order, 25, "", "revised mass matrix terms"));
  t.push_back(mat(U, "DAMP", R, order, 25, "", "revised damping matrix terms"));
  t.push_back(mat(U, "STIFF", R, order, 25, "", "revised stiffness matrix terms"));
  t.push_back(mat(U, "PHI", R, nu, 25, "", "revised PHI terms"));
  // ---- EDITT (Segment 2) ----
  const std::string_view E = "EDITT";
  t.push_back(vec(E, "NMODE2", I, 10, "", "modes to retain, one entry per component on the C.D.F."));
  t.push_back(mat(E, "MODES", I, DimSpec{50, "", "NMODE2"}, 10, "", "mode numbers to retain, column I for component I"));
  t.push_back(scalar(E, "DELETE", R, "", "name (F6.2) of the component to purge; no mode editing when non-zero"));
  // ---- SYN (Segment 3) ----
  const std::string_view Y = "SYN";
  t.push_back(scalar(Y, "NCOMP", I, "", "number of components assembled (repeats counted)"));
  t.push_back(vec(Y, "PRENAM", R, 10, "", "component names (F6.2) in assembly order"));
  t.push_back(scalar(Y, "NROWG", I, "", "number of constraint equations (rows of G)"));
  t.push_back(vec(Y, "KDEP", I, 25, "", "dependent system p-coordinates, NROWG entries"));
  t.push_back(mat(Y, "G", R, DimSpec{25, "NROWG", ""}, 100, "", "constraint matrix, G u = 0, one column per system u-coordinate"));
  // ---- SHAKE (Segment 4) ----
  const std::string_view K = "SHAKE";
  t.push_back(scalar(K, "NAXLE", I, "", "number of forced u-coordinates"));
  t.push_back(scalar(K, "NWHEEL", I, "", "number of wheelset cards following SHAKE"));
  t.push_back(vec(K, "LAXLE", I, 100, "", "system u-coordinates where forces are applied"));
  t.push_back(vec(K, "FORC0", R, 100, "", "harmonic force or displacement coefficients (Appendix A)"));
  t.push_back(vec(K, "FORC1", R, 100, "", "velocity-dependent force coefficients"));
  t.push_back(vec(K, "FORC2", R, 100, "", "acceleration-dependent force coefficients"));
  t.push_back(vec(K, "PHAS0", R, 100, "cycles", "constant phase lag"));
  t.push_back(vec(K, "PHAS1", R, 100, "s", "time lag (l/V for trailing wheelsets)"));
  t.push_back(scalar(K, "KIND", I, "", "0 displacement, 1 velocity, 2 acceleration response"));
  t.push_back(scalar(K, "KONVS", I, "", "1 = static correction after modal truncation", 1.0));
  t.push_back(scalar(K, "NLOOK", I, "", "number of response u-coordinates"));
  t.push_back(vec(K, "LOOK", I, 100, "", "system u-coordinates where response is wanted"));
  t.push_back(vec(K, "NPLOT", I, 100, "", "1 = plot the response at the matching LOOK entry"));
  t.push_back(scalar(K, "OMIN", R, "Hz", "lowest frequency of the spectrum (> 0)"));
  t.push_back(scalar(K, "OMAX", R, "Hz", "highest frequency of the spectrum"));
  t.push_back(scalar(K, "NFREQ", I, "", "number of divisions of the spectrum; 0 = no frequency response"));
  t.push_back(scalar(K, "NPSD", I, "", "number of PSD input points (>= 2 for random response)"));
  t.push_back(scalar(K, "FLIM", R, "Hz", "upper limit of the RMS integration; 0 means OMAX"));
  t.push_back(scalar(K, "NSINE", I, "", "number of sine amplitude input points (>= 2)"));
  t.push_back(vec(K, "AMP", R, 50, "", "PSD or sine amplitude at the CYCLS frequencies"));
  t.push_back(vec(K, "CYCLS", R, 50, "Hz", "frequencies of the AMP data, increasing"));
  t.push_back(scalar(K, "NFOUR", I, "", "number of Fourier terms; 0 = no periodic response"));
  t.push_back(scalar(K, "AOVER2", R, "", "static Fourier coefficient (NTIME=0 only)"));
  t.push_back(vec(K, "A", R, 100, "", "Fourier cosine coefficients (NTIME=0 only)"));
  t.push_back(vec(K, "B", R, 100, "", "Fourier sine coefficients (NTIME=0 only)"));
  t.push_back(scalar(K, "PERIOD", R, "s", "period of the periodic excitation"));
  t.push_back(scalar(K, "NTIME", I, "", "number of waveform points; 0 = Fourier coefficients given"));
  t.push_back(vec(K, "WAVE", R, 100, "", "waveform amplitude at the TIME points"));
  t.push_back(vec(K, "TIME", R, 100, "s", "times of the WAVE points, TIME(1)=0, TIME(NTIME)=PERIOD"));
  return t;
}

std::string dims_text(const VarSpec& v) {
  if (v.dims.empty()) return "";
  std::string s = "(";
  for (std::size_t k = 0; k < v.dims.size(); ++k) {
    if (k) s += ",";
    s += std::to_string(v.dims[k].declared);
  }
  return s + ")";
}

std::string sizing_text(const VarSpec& v) {
  if (v.dims.empty()) return "scalar";
  const DimSpec& lead = v.dims.front();
  if (v.dims.size() == 1) return "grows as needed";
  if (!lead.follows.empty()) return "rows widen to " + std::string(lead.follows);
  if (!lead.follows_max.empty()) return "rows widen to the largest " + std::string(lead.follows_max);
  return "rows fixed at " + std::to_string(lead.declared);
}

std::string default_text(double d) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", d);
  return buf;
}

}  // namespace

const std::vector<VarSpec>& variable_table() {
  static const std::vector<VarSpec> table = build_table();
  return table;
}

const VarSpec* find_variable(std::string_view group, std::string_view name) {
  for (const VarSpec& v : variable_table())
    if (v.group == group && v.name == name) return &v;
  return nullptr;
}

const std::vector<std::string_view>& group_names() {
  static const std::vector<std::string_view> names = {"START", "COMPO", "UPDATE", "EDITT", "SYN", "SHAKE"};
  return names;
}

bool is_group(std::string_view name) {
  for (std::string_view g : group_names())
    if (g == name) return true;
  return false;
}

std::string namelist_reference_markdown() {
  std::string md;
  md += "# Namelist reference\n\n";
  md += "Generated from `src/deck/variables.cpp` by `namelist_reference_markdown()`; do not edit by hand\n";
  md += "(a unit test checks that this file equals the generated text).\n\n";
  md += "Types follow Fortran implicit typing (I-N integer, others real). Dimensions are the 1976\n";
  md += "declarations. A matrix is filled column by column using its leading dimension; for a bigger\n";
  md += "model the leading dimension widens to the size variable named below (the larger of the two\n";
  md += "is used). The trailing (or only) dimension may grow up to the size limits. Unassigned elements\n";
  md += "take the default. START values persist through the run; every other group starts from the\n";
  md += "defaults.\n";
  for (std::string_view g : group_names()) {
    md += "\n## " + std::string(g) + "\n\n";
    md += "| Name | Type | 1976 dims | Sizing | Default | Units | Meaning |\n";
    md += "|---|---|---|---|---|---|---|\n";
    for (const VarSpec& v : variable_table()) {
      if (v.group != g) continue;
      md += "| " + std::string(v.name) + " | " + (v.type == VarType::integer ? "integer" : "real") + " | " +
            dims_text(v) + " | " + sizing_text(v) + " | " + default_text(v.default_value) + " | " +
            std::string(v.units) + " | " + std::string(v.meaning) + " |\n";
    }
  }
  return md;
}

}  // namespace dynalist::deck
