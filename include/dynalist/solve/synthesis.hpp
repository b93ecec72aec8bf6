// Segment 2 (editing the C.D.F.) and Segment 3 (synthesis), docs/theory.md.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"
#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/eigen.hpp"
#include "dynalist/solve/least_damped.hpp"
#include "dynalist/solve/modal_data.hpp"

namespace dynalist::solve {

// ---- Segment 2 ----
// Keep, per component in C.D.F. order, the listed 1-based mode numbers (in the order given).
// Problems are returned, not thrown, so the caller can cite the EDITT card. Empty = valid.
struct EditProblem {
  int component = 0;  // 0-based index on the C.D.F.
  int entry = 0;      // 0-based index into its mode list (-1 = the count itself)
  std::string message;
};
std::vector<EditProblem> check_mode_selection(const std::vector<ComponentData>& cdf,
                                              const std::vector<std::vector<int>>& keep);
// The same against `modes_on_file[i]` modes of cdf[i] (--check counts them without solving; cdf
// gives the names only).
std::vector<EditProblem> check_mode_selection(const std::vector<ComponentData>& cdf,
                                              const std::vector<int>& modes_on_file,
                                              const std::vector<std::vector<int>>& keep);
// Applies a checked selection. Returns warnings such as a split conjugate pair.
std::vector<std::string> keep_modes(std::vector<ComponentData>& cdf, const std::vector<std::vector<int>>& keep);

// DELETE = name: "" when the name is on the C.D.F., otherwise the reason.
std::string check_delete(const std::vector<ComponentData>& cdf, double name);
// Erases every component of that name (there is one on a valid file). Returns how many.
int delete_component(std::vector<ComponentData>& cdf, double name);
// Index of the first component of that name on the C.D.F., -1 when absent.
int find_component(const std::vector<ComponentData>& cdf, double name);

// ---- Segment 3 ----
struct SynthesisInput {
  std::vector<int> components;  // indices into the C.D.F., PRENAM order (may repeat)
  Mat g;                        // NROWG x NUNCOT (system u-coordinates), dense; used when g_sparse is unset
  SpMat g_sparse;               // the same G, sparse (the deck reader fills this one); set = has rows or cols
  std::vector<int> kdep;        // NROWG dependent system p-coordinates, 0-based
};

// G as given (g_sparse when set, else g), compressed, widened or cut to exactly nu columns
// (check_synthesis reports non-zero columns beyond nu).
SpMat constraint_matrix(const SynthesisInput& in, int nu);
int constraint_rows(const SynthesisInput& in);  // NROWG

// A rule of Section 2.3 broken; names the G rows / p-coordinates involved (1-based in text).
struct SynthesisProblem {
  std::vector<int> rows;      // 0-based G rows concerned
  std::vector<int> p_coords;  // 0-based system p-coordinates concerned
  std::string message;
};

// A dense matrix of the synthesised system: real for a real system (no component modes, so its
// imaginary parts are exact zeros), complex otherwise; the other part is empty. A real system is
// solved, projected and blocked in real arithmetic; complex() and sparse() give either part in
// complex form for the callers that work in complex arithmetic (small systems, the sensitivities).
struct SystemMatrix {
  Mat re;
  CMat cx;
  CMat complex() const;    // a dense complex copy
  CSpMat sparse() const;   // complex, its exact zeros dropped (as sparseView)
};

struct SystemModel {
  int nu = 0;      // NUNCOT
  int np = 0;      // NCTOTS
  int ncolt = 0;   // state dimension of the synthesised system
  std::vector<int> u_offset, p_offset;  // first system u / p (0-based) of each assembled component
  SystemMatrix E, F;         // E_s, F_s (NCOLT x NCOLT)
  SystemMatrix to_u;         // NUNCOT x NCOLT: system state -> physical u displacement
  SystemMatrix force_to_state;  // NCOLT x NUNCOT: g_s = force_to_state * F_u
  bool real = false;         // no component modes: the matrices are real (held in their re parts)
  bool truncated = false;
  ModalData assembled;  // phi, beta, M, C, K filled; modal part empty
};

// Validates (returns problems instead of throwing) then assembles.
std::vector<SynthesisProblem> check_synthesis(const std::vector<ComponentData>& cdf, const SynthesisInput& in);
SystemModel synthesize(const std::vector<ComponentData>& cdf, const SynthesisInput& in);

// ---- the sparse system path (docs/theory.md "The sparse system path") ----
// The assembled uncoupled system and the displacement-level elimination p = beta q, built in
// O(nnz) from triplets (no dense NCTOTS x NCTOTS matrix): phi, beta, M, C, K, names, nu.
// beta's dependent rows come from a sparse LU of (G PHI)_d. Every component enters with all its
// physical coordinates (component modes are not used, so Segment 2 truncation does not apply).
// Checks (check_synthesis) first; throws NumericalError("system", ...) like synthesize.
ModalData assemble_sparse(const std::vector<ComponentData>& cdf, const SynthesisInput& in);

// beta^T X beta for X = M, C, K of an assembled block (compressed, explicit zeros dropped).
struct ReducedSystem {
  SpMat mass, damping, stiffness;  // NINDEP x NINDEP
};
ReducedSystem reduce(const ModalData& assembled);

// The `count` least-damped (rightmost) modes of an assembled system by least_damped_modes on its
// reduced M, C, K (a conjugate pair cut by count is kept whole), with their u-vectors
// PHI beta q (NUNCOT x modes, unscaled as q).
struct SparseSystemModes {
  LeastDampedModes modes;
  CMat u_vectors;
};
SparseSystemModes least_damped_system_modes(const ModalData& assembled, const ReducedSystem& reduced, int count);

struct SystemModes {
  EigenResult eigen;
  CMat u_vectors;  // NUNCOT x NCOLT, unscaled
  ModalData modal; // complete M.D.F. content
};
// The eigen solution and u-vectors alone (what a velocity sweep tracks); `modal` stays empty.
SystemModes system_modes(const SystemModel& system, const EigenOptions& options = {});
// The M.D.F. content of solved modes: force projection and near-defective blocks (whose warnings
// are appended to `warnings`).
ModalData system_modal_data(const SystemModel& system, const SystemModes& modes, std::vector<std::string>& warnings);
// The same, taking from `modes` what it no longer needs: the u-vectors move into the result, the
// state vectors psi and chi are released once the force projection is formed and the Schur form
// after the blocks (Segment 3, whose listing and JSON read the eigenvalues and the eigen summary).
ModalData take_modal_data(const SystemModel& system, SystemModes& modes, std::vector<std::string>& warnings);
// Both: the modes with `modal` filled, its warnings among the eigen warnings (Segment 3).
SystemModes solve_system(const SystemModel& system, const EigenOptions& options = {});

// M.D.F. for a one-component "system" straight from Segment 1.
ModalData component_modal_data(const model::ComponentModel& component, const ComponentModes& modes);

}  // namespace dynalist::solve
