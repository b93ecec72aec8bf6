// COMGEN and TRAIN without the namelist: the COMPO facts they need, given directly.
// builders.hpp's build_comgen/build_train read these from deck::GroupValues and call here,
// so the element physics can be tested without the namelist parser.
#pragma once
#include <array>

#include "dynalist/core/error.hpp"
#include "dynalist/core/linalg.hpp"
#include "dynalist/core/location.hpp"
#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/model/builders.hpp"

namespace dynalist::model {

// What COMPO says about a generated component. Matrices may be empty (= zero); otherwise
// they are n x n (n = ncon + nfree) and the generated elements are added onto them.
struct GeneratedBase {
  double name = 0.0;
  int nu = 0, ncon = 0, nfree = 0;
  Mat mass, damping, stiffness;
  SourceLoc loc;       // the $COMPO group
  SourceLoc nu_loc;    // where NU was given (falls back to loc)
  SourceLoc n_loc;     // where NCON/NFREE were given (falls back to loc)
};

// Reads COMNAM, NU, NCON, NFREE and AMASS/DAMP/STIFF from COMPO; UPDATE (when given) replaces
// COMPO's matrix terms before the generated elements are added, recorded in `updates`.
GeneratedBase generated_base(const deck::GroupValues& compo, const deck::GroupValues* update,
                             std::vector<UpdatedTerm>& updates);

ComgenResult build_comgen(const GeneratedBase& base, const deck::ComgenInput& cards, Diagnostics& diags);
ComponentModel build_train(const GeneratedBase& base, const deck::TrainInput& cards, Diagnostics& diags);

using Vec3 = std::array<double, 3>;
// Local spring frame from node positions: x_l from N2 to N1, y_l in the N1-N2-NR plane normal
// to x_l toward NR, z_l = x_l x y_l. Rows are the axes' global direction cosines. Throws
// InputError at loc when the three points are co-linear (or N1 and N2 coincide).
std::array<Vec3, 3> spring_local_frame(const Vec3& r1, const Vec3& r2, const Vec3& rr, const SourceLoc& loc);

// Degrees of freedom of a node, in card order: x, y, z, theta-x, theta-y, theta-z.
inline constexpr int kNodeDofs = 6;

}  // namespace dynalist::model
