#include "dynalist/cli/strict_limits.hpp"

#include <string>

#include "dynalist/core/limits.hpp"

namespace dynalist::cli {
namespace {

using L = LegacyLimits;

void limit(long value, long max, const std::string& what, const SourceLoc& loc) {
  if (value > max)
    throw InputError(loc, what + " = " + std::to_string(value) + " exceeds the 1976 program limit of " +
                              std::to_string(max) + " (Section 2.6; drop --strict-limits to lift it)");
}

void scalar(const deck::GroupValues& g, const char* name, long max) {
  if (g.has(name)) limit(g.integer(name), max, name, g.loc_of(name));
}

}  // namespace

void check_legacy_limits(const deck::Case& c) {
  if (!c.group) return;
  const deck::GroupValues& g = *c.group;
  switch (c.ntype) {
    case 1: {
      long n = g.integer("NCON") + g.integer("NFREE");
      limit(n, L::component_dof, "NCON+NFREE", g.loc_of(g.has("NFREE") ? "NFREE" : "NCON"));
      scalar(g, "NU", L::component_u);
      if (c.comgen) limit(c.comgen->control.nnod, L::nodes, "NNOD", c.comgen->control.loc);
      break;
    }
    case 3:
      scalar(g, "NCOMP", L::ncomp);
      scalar(g, "NROWG", L::nrowg);
      break;
    case 4:
      scalar(g, "NAXLE", L::naxle);
      scalar(g, "NLOOK", L::nlook);
      scalar(g, "NPSD", L::npsd);
      scalar(g, "NSINE", L::nsine);
      scalar(g, "NFREQ", L::nfreq);
      scalar(g, "NFOUR", L::nfour);
      scalar(g, "NTIME", L::ntime);
      break;
    default:
      break;
  }
}

void check_legacy_cdf_size(int components, const SourceLoc& where) {
  limit(components, L::cdf_components, "the number of components on the C.D.F.", where);
}

void check_legacy_system_size(int nctots, int nuncot, int ncolt, const SourceLoc& where) {
  limit(nctots, L::system_p, "NCTOTS (system p-coordinates)", where);
  limit(nuncot, L::system_u, "NUNCOT (system u-coordinates)", where);
  limit(ncolt, L::ncolt, "NCOLT (system eigenvalues)", where);
}

void check_legacy_response_size(long nfreq, int ncolt, const SourceLoc& where) {
  limit(nfreq * ncolt, L::nfreq_times_ncolt, "NFREQ x NCOLT", where);
}

}  // namespace dynalist::cli
