// COMGEN's nodal skeleton: which node DOF is constrained, a p-coordinate, a rigid-body slave
// or on flexible modes, expressed as one map  nodal DOFs = T p. Validates the numbering.
#pragma once
#include <array>
#include <map>

#include "dynalist/core/error.hpp"
#include "dynalist/core/linalg.hpp"
#include "dynalist/deck/fixed_inputs.hpp"
#include "dynalist/model/comgen.hpp"

namespace dynalist::model {

struct KinematicMap {
  Mat t;                               // 6*NNOD x n
  std::map<int, int> index;            // node number -> position in the geometry cards
  std::vector<std::array<double, 3>> position;  // per position
  std::vector<std::array<int, 6>> constrained;  // per position, 0/1

  bool has(int node) const { return index.count(node) != 0; }
  // Rows of T for one node's six DOFs (6 x n).
  Mat node_rows(int node) const { return t.middleRows(6 * index.at(node), 6); }
  std::array<double, 3> where(int node) const { return position[static_cast<std::size_t>(index.at(node))]; }
};

// Checks the cards against NNOD/NCON/NFREE and builds T. Throws InputError naming the card.
KinematicMap build_kinematic_map(const GeneratedBase& base, const deck::ComgenInput& cards, Diagnostics& diags);

// PHI (NU x n) from the nodal u-coordinate cards; checks the u numbering against NU.
Mat build_u_map(const GeneratedBase& base, const deck::ComgenInput& cards, const KinematicMap& map);

// Column where DOF field k (0..5) of a (7I5) nodal card starts.
inline int dof_column(int k) { return 5 * (k + 1) + 1; }

}  // namespace dynalist::model
