#include "dynalist/cli/size_guards.hpp"

#include <string>

namespace dynalist::cli {
namespace {

void guard(const deck::GroupValues& g, const char* name, long max) {
  if (!g.has(name)) return;
  const double v = g.real(name);  // the raw value: a huge count must not wrap through long
  if (v > static_cast<double>(max))
    throw InputError(g.loc_of(name), std::string(name) + " = " + std::to_string(g.integer(name)) +
                                         " exceeds the size limit " + std::to_string(max) +
                                         " (raise it with --max-size)");
}

// The response holds one curve of `count` points per LOOK entry: bound the product too.
void guard_product(const deck::GroupValues& g, const char* count, long max) {
  if (!g.has(count) || !g.has("NLOOK")) return;
  const double n = g.real(count), nlook = g.real("NLOOK");
  if (n > 0 && nlook > 0 && n * nlook > static_cast<double>(max))
    throw InputError(g.loc_of(count), std::string(count) + " x NLOOK = " + std::to_string(g.integer(count)) + " x " +
                                          std::to_string(g.integer("NLOOK")) + " response points exceed the size limit " +
                                          std::to_string(max) + " (raise it with --max-size)");
}

// NCON and NFREE may each pass while their sum, the order of every component matrix, does not.
void guard_order(const deck::GroupValues& g, long max) {
  const double n = g.real("NCON") + g.real("NFREE");
  if (n > static_cast<double>(max))
    throw InputError(g.loc_of(g.has("NFREE") ? "NFREE" : "NCON"),
                     "NCON+NFREE = " + std::to_string(g.integer("NCON") + g.integer("NFREE")) +
                         " exceeds the size limit " + std::to_string(max) + " (raise it with --max-size)");
}

}  // namespace

void check_size_limits(const deck::Case& c, const SizeLimits& limits) {
  if (!c.group) return;
  const deck::GroupValues& g = *c.group;
  switch (c.ntype) {
    case 1:
      guard(g, "NU", limits.max_dimension);
      guard(g, "NCON", limits.max_dimension);
      guard(g, "NFREE", limits.max_dimension);
      guard_order(g, limits.max_dimension);
      break;
    case 3:
      guard(g, "NCOMP", limits.max_dimension);
      guard(g, "NROWG", limits.max_dimension);
      break;
    case 4:
      guard(g, "NAXLE", limits.max_dimension);
      guard(g, "NLOOK", limits.max_dimension);
      guard(g, "NPSD", limits.max_dimension);
      guard(g, "NSINE", limits.max_dimension);
      guard(g, "NWHEEL", limits.max_dimension);
      guard(g, "NFREQ", limits.max_frequencies);
      guard(g, "NFOUR", limits.max_fourier_terms);
      guard(g, "NTIME", limits.max_time_points);
      guard_product(g, "NFREQ", limits.max_array_elements);
      guard_product(g, "NFOUR", limits.max_array_elements);
      break;
    default:
      break;
  }
}

}  // namespace dynalist::cli
