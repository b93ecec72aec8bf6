#include "dynalist/cli/memory_estimate.hpp"

#include "dynalist/core/error.hpp"

namespace dynalist::cli {
namespace {

constexpr double kReal = 8, kComplex = 16;  // bytes per matrix element

// A state-space eigenproblem of order s and what follows it, as so many complex s x s matrices:
// the matrix, LAPACK's working copy, right and left eigenvectors, the Schur form and vectors of
// the modal blocks, the modal data on the M.D.F. and its encoding, the JSON of the modes. The
// counts are the measured peaks (docs/performance.md, "Memory of a case").
constexpr int kComponentEigenMatrices = 16;  // Segment 1, order 2 NFREE
constexpr int kSystemMatrices = 20;          // Segment 3, order s, E and F included
double complex_matrices_bytes(double s, int count) { return count * kComplex * s * s; }

}  // namespace

MemoryEstimate segment1_memory(const deck::GroupValues& compo) {
  const double nu = compo.has("NU") ? compo.real("NU") : 0, ncon = compo.has("NCON") ? compo.real("NCON") : 0,
               nfree = compo.has("NFREE") ? compo.real("NFREE") : 0;
  const double n = ncon + nfree;
  MemoryEstimate e;
  e.bytes = kReal * (3 * n * n + nu * n) + complex_matrices_bytes(2 * nfree, kComponentEigenMatrices);
  e.loc = compo.has("NFREE") ? compo.loc_of("NFREE") : compo.loc();
  e.sizes = "NU = " + std::to_string(compo.has("NU") ? compo.integer("NU") : 0) + ", NCON+NFREE = " +
            std::to_string(static_cast<long long>(n)) + ", NFREE = " + std::to_string(static_cast<long long>(nfree));
  return e;
}

MemoryEstimate segment3_memory(const deck::GroupValues& syn, const request::SynRequest& request,
                               const std::vector<solve::ComponentData>& cdf) {
  double states = 0;
  for (int index : request.input.components) {
    const solve::ComponentData& c = cdf[static_cast<std::size_t>(index)];
    const double kept = c.modes.right.cols() > 0 ? static_cast<double>(c.modes.right.cols()) : 2.0 * c.model.nfree;
    states += 2.0 * c.model.ncon + kept;
  }
  states -= 2.0 * static_cast<double>(solve::constraint_rows(request.input));
  if (states < 0) states = 0;
  MemoryEstimate e;
  e.bytes = complex_matrices_bytes(states, kSystemMatrices);
  e.loc = syn.loc();
  e.sizes = std::to_string(request.input.components.size()) + " components, " +
            std::to_string(static_cast<long long>(states)) + " system states";
  return e;
}

core::MemoryLimit memory_limit(double max_memory) {
  if (max_memory > 0) return {max_memory, "--max-memory"};
  return core::available_memory();
}

void check_memory(const MemoryEstimate& estimate, const core::MemoryLimit& limit) {
  if (!(estimate.bytes > limit.bytes)) return;
  throw InputError(estimate.loc, "the case needs about " + core::format_bytes(estimate.bytes) +
                                     " for its dense matrices (" + estimate.sizes + "), more than the " +
                                     core::format_bytes(limit.bytes) + " of memory available (" + limit.source +
                                     "; --max-memory SIZE sets the limit)");
}

}  // namespace dynalist::cli
