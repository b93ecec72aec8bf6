// Segments 1-3 of a deck in memory for the speed sweep: no tapes, velocity overridden.
#include <algorithm>
#include <array>
#include <functional>
#include <utility>

#include "dynalist/cli/sweep.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/model/builders.hpp"
#include "dynalist/request/edit_request.hpp"
#include "dynalist/request/syn_request.hpp"
#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "dynalist/solve/sweep_sensitivity.hpp"

namespace dynalist::cli {

namespace {

// The cases through the last NTYPE=3 case in order (NEWTAP=0 starts a new C.D.F., Segment 2
// edits apply): the C.D.F. that case synthesises and its SYN request.
struct DeckRequest {
  std::vector<solve::ComponentData> cdf;
  solve::SynthesisInput syn;
};
DeckRequest deck_request(const std::vector<deck::Case>& cases, Diagnostics& diags) {
  int last3 = -1;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (cases[i].ntype == 5) break;
    if (cases[i].ntype == 3) last3 = static_cast<int>(i);
  }
  if (last3 < 0) throw InputError(SourceLoc{}, "the deck has no Segment 3 (NTYPE=3) case to sweep");

  DeckRequest out;
  std::vector<solve::ComponentData>& cdf = out.cdf;
  for (int i = 0; i <= last3; ++i) {
    const deck::Case& c = cases[static_cast<std::size_t>(i)];
    if (c.ntype == 1) {
      if (c.start.integer("NEWTAP") == 0) cdf.clear();
      solve::ComponentData data;
      data.model = model::build_component(c, diags).model;
      for (const auto& existing : cdf)
        if (model::same_name(existing.model.name, data.model.name))
          throw InputError(c.group->loc_of("COMNAM"),
                           "component " + model::component_name(data.model.name) + " is already on the component data file");
      if (data.model.nfree > 0) {
        solve::ComponentModes modes = solve::solve_component(data.model);
        data.modes = modes.eigen.modes;
        data.modes_computed = static_cast<int>(data.modes.eigenvalues.size());
        for (int k = 0; k < data.modes_computed; ++k) data.mode_numbers.push_back(k + 1);
      }
      cdf.push_back(std::move(data));
    } else if (c.ntype == 2) {
      request::EditRequest edit = request::edit_request(*c.group, cdf, diags);
      if (edit.delete_component)
        std::erase_if(cdf, [&](const solve::ComponentData& d) { return model::same_name(d.model.name, edit.delete_name); });
      else
        for (const auto& w : solve::keep_modes(cdf, edit.keep)) diags.warn("component data file", w);
    } else if (c.ntype == 3 && i == last3) {
      out.syn = request::syn_request(*c.group, cdf).input;
    }
  }
  return out;
}

// The sparse system path's assembled and reduced system of the deck.
struct SparseDeckSystem {
  solve::ModalData assembled;
  solve::ReducedSystem reduced;
};
SparseDeckSystem assemble_deck(const std::vector<deck::Case>& cases, Diagnostics& diags) {
  const DeckRequest r = deck_request(cases, diags);
  SparseDeckSystem out;
  out.assembled = solve::assemble_sparse(r.cdf, r.syn);
  out.reduced = solve::reduce(out.assembled);
  return out;
}

// The `count` rightmost modes of the sparse system at velocity v (at most 2 DOF), exactly that
// many: a conjugate pair that least_damped_modes keeps whole at the cut loses its second member,
// so every speed gives the same number of modes to track.
solve::SparseSystemModes rightmost_modes(const SparseDeckSystem& d, int count, double v) {
  count = static_cast<int>(std::min<Eigen::Index>(count, 2 * d.reduced.mass.rows()));
  solve::SparseSystemModes m;
  m.u_vectors = CMat(d.assembled.nu, 0);
  if (count <= 0) return m;  // no degree of freedom: no mode
  m = solve::least_damped_system_modes(d.assembled, d.reduced, count);
  if (m.modes.eigenvalues.size() < count) {
    std::string why;
    for (const auto& w : m.modes.warnings) why += (why.empty() ? "" : "; ") + w;
    throw NumericalError("system", "at velocity " + format_double("%.9g", v) + ": " + why);
  }
  m.modes.eigenvalues.conservativeResize(count);
  m.modes.vectors.conservativeResize(Eigen::NoChange, count);
  m.modes.residuals.conservativeResize(count);
  m.u_vectors.conservativeResize(Eigen::NoChange, count);
  return m;
}

// d lambda/dp for every deck parameter p of `at`, by derivative(plus, minus, h) from the decks
// with p + h and p - h (h = 1e-3 |p|); sorted by |d Re(lambda)/dp * p|, largest first, each
// parameter done reported to progress as "sensitivity" k of N.
using ParameterDerivative =
    std::function<cplx(const std::vector<deck::Case>& plus, const std::vector<deck::Case>& minus, double h)>;
std::vector<Sensitivity> each_parameter(const std::vector<deck::Case>& at, const ParameterDerivative& derivative,
                                        core::Progress& progress) {
  std::vector<Sensitivity> out;
  const std::vector<request::DeckParameter> parameters = request::deck_parameters(at);
  for (const request::DeckParameter& p : parameters) {
    const double h = 1e-3 * std::abs(p.value);
    std::vector<deck::Case> plus = at, minus = at;
    request::parameter_ref(plus, p) = p.value + h;
    request::parameter_ref(minus, p) = p.value - h;
    Sensitivity s;
    s.parameter = p;
    s.derivative = derivative(plus, minus, h);
    s.relative = s.derivative.real() * p.value;
    out.push_back(std::move(s));
    progress.step("sensitivity", static_cast<long>(out.size()), static_cast<long>(parameters.size()));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Sensitivity& a, const Sensitivity& b) { return std::abs(a.relative) > std::abs(b.relative); });
  return out;
}

}  // namespace

DeckSystem synthesize_deck(const std::vector<deck::Case>& cases, Diagnostics& diags) {
  DeckRequest r = deck_request(cases, diags);
  DeckSystem out;
  out.syn = std::move(r.syn);
  out.system = solve::synthesize(r.cdf, out.syn);
  out.cdf = std::move(r.cdf);
  return out;
}

DeckSystem evaluate_deck(const std::vector<deck::Case>& cases, Diagnostics& diags) {
  DeckSystem d = synthesize_deck(cases, diags);
  d.modes = solve::system_modes(d.system);  // no M.D.F. content: a sweep writes no tapes
  for (const auto& w : d.modes.eigen.warnings) diags.warn("system", w);
  return d;
}

solve::SweepSample sweep_sample(const std::vector<deck::Case>& cases, double v) {
  std::vector<deck::Case> at = cases;
  request::set_wheelset_velocity(at, v);
  Diagnostics quiet;  // the warnings of the normal run; not repeated at every speed
  DeckSystem d = evaluate_deck(at, quiet);
  solve::SweepSample s;
  s.velocity = v;
  s.eigenvalues = d.modes.eigen.modes.eigenvalues;
  s.u_vectors = d.modes.u_vectors;
  s.right = d.modes.eigen.modes.right;
  s.left = d.modes.eigen.modes.left;
  return s;
}

std::vector<Sensitivity> sensitivities(const std::vector<deck::Case>& cases, double v, int column,
                                       core::Progress& progress) {
  std::vector<deck::Case> at = cases;
  request::set_wheelset_velocity(at, v);
  Diagnostics quiet;
  const DeckSystem base = evaluate_deck(at, quiet);
  const auto& modes = base.modes.eigen.modes;
  if (column < 0 || column >= modes.eigenvalues.size())
    throw NumericalError("sensitivity", "no system mode " + std::to_string(column + 1));
  const cplx lambda = modes.eigenvalues(column);
  const CVec psi = modes.right.col(column), chi = modes.left.col(column);

  // The system with the perturbed component matrices and the base component modes.
  auto frozen = [&](const std::vector<deck::Case>& perturbed) {
    Diagnostics q;
    DeckSystem d = synthesize_deck(perturbed, q);
    std::vector<solve::ComponentData> cdf = base.cdf;
    for (std::size_t i = 0; i < cdf.size(); ++i) cdf[i].model = d.cdf.at(i).model;
    return solve::synthesize(cdf, base.syn);
  };

  return each_parameter(
      at,
      [&](const std::vector<deck::Case>& plus, const std::vector<deck::Case>& minus, double h) {
        const solve::SystemModel sp = frozen(plus), sm = frozen(minus);
        const CMat dE = (sp.E.complex() - sm.E.complex()) / (2.0 * h), dF = (sp.F.complex() - sm.F.complex()) / (2.0 * h);
        return solve::eigenvalue_derivative(base.system.E.complex(), chi, psi, lambda, dE, dF);
      },
      progress);
}

solve::SweepSample sparse_sweep_sample(const std::vector<deck::Case>& cases, double v, int count) {
  std::vector<deck::Case> at = cases;
  request::set_wheelset_velocity(at, v);
  Diagnostics quiet;  // the warnings of the normal run; not repeated at every speed
  const solve::SparseSystemModes m = rightmost_modes(assemble_deck(at, quiet), count, v);
  solve::SweepSample s;
  s.velocity = v;
  s.eigenvalues = m.modes.eigenvalues;
  s.u_vectors = m.u_vectors;
  return s;
}

std::vector<Sensitivity> sparse_sensitivities(const std::vector<deck::Case>& cases, double v, int column, int count,
                                              core::Progress& progress) {
  std::vector<deck::Case> at = cases;
  request::set_wheelset_velocity(at, v);
  Diagnostics quiet;
  const SparseDeckSystem base = assemble_deck(at, quiet);
  const solve::SparseSystemModes modes = rightmost_modes(base, count, v);
  if (column < 0 || column >= modes.modes.eigenvalues.size())
    throw NumericalError("sensitivity", "no system mode " + std::to_string(column + 1));
  const cplx lambda = modes.modes.eigenvalues(column);
  const CVec q = modes.modes.vectors.col(column);
  const solve::ReducedSystem& r = base.reduced;
  const CVec y = solve::quadratic_left_vector(r.mass, r.damping, r.stiffness, lambda, q);

  return each_parameter(
      at,
      [&](const std::vector<deck::Case>& plus, const std::vector<deck::Case>& minus, double h) {
        Diagnostics q1, q2;
        const solve::ReducedSystem sp = assemble_deck(plus, q1).reduced, sm = assemble_deck(minus, q2).reduced;
        // M, C, K are linear in each parameter, so the central difference is the derivative.
        const double w = 1.0 / (2.0 * h);
        const SpMat dM = (sp.mass - sm.mass) * w, dC = (sp.damping - sm.damping) * w,
                    dK = (sp.stiffness - sm.stiffness) * w;
        return solve::quadratic_eigenvalue_derivative(r.mass, r.damping, y, q, lambda, dM, dC, dK);
      },
      progress);
}

}  // namespace dynalist::cli
