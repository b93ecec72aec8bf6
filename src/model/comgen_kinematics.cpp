#include "dynalist/model/comgen_kinematics.hpp"

#include <set>
#include <string>
#include <vector>

namespace dynalist::model {
namespace {

const char* const kDofName[6] = {"x", "y", "z", "theta-x", "theta-y", "theta-z"};

SourceLoc at(SourceLoc loc, int column) {
  loc.column = column;
  return loc;
}

std::string node_dof(int node, int k) { return "node " + std::to_string(node) + " " + kDofName[k]; }

void expect_count(std::size_t have, int want, const char* what, const char* control, const SourceLoc& loc) {
  if (static_cast<long>(have) != static_cast<long>(want))
    throw InputError(loc, std::string("expected ") + std::to_string(want) + " " + what + " (" + control +
                              "), found " + std::to_string(have));
}

void check_counts(const deck::ComgenInput& c) {
  const auto& k = c.control;
  if (k.nnod < 1) throw InputError(at(k.loc, 1), "NNOD must be at least 1 (found " + std::to_string(k.nnod) + ")");
  const int counts[] = {k.nmod, k.nrig, k.nwl, k.nsprn, k.nmas};
  const char* names[] = {"NMOD", "NRIG", "NWL", "NSPRN", "NMAS"};
  for (int i = 0; i < 5; ++i)
    if (counts[i] < 0)
      throw InputError(at(k.loc, 5 * (i + 1) + 1), std::string(names[i]) + " must not be negative");
  expect_count(c.geometry.size(), k.nnod, "nodal geometry cards", "NNOD", k.loc);
  expect_count(c.constraints.size(), k.nnod, "nodal constraint cards", "NNOD", k.loc);
  expect_count(c.p_coordinates.size(), k.nnod, "nodal p-coordinate cards", "NNOD", k.loc);
  expect_count(c.u_coordinates.size(), k.nnod, "nodal u-coordinate cards", "NNOD", k.loc);
  expect_count(c.modal_p.size(), k.nmod, "modal p-coordinate cards", "NMOD", k.loc);
  expect_count(c.modes.size(), k.nmod, "mode cards", "NMOD", k.loc);
  expect_count(c.rigid_bodies.size(), k.nrig, "rigid body element cards", "NRIG", k.loc);
  expect_count(c.wheelsets.size(), k.nwl, "wheelset element cards", "NWL", k.loc);
  expect_count(c.springs.size(), k.nsprn, "spring-damper element cards", "NSPRN", k.loc);
  expect_count(c.masses.size(), k.nmas, "nodal mass cards", "NMAS", k.loc);
}

// The constraint, p and u cards come one per node in the geometry-card order.
void check_node_order(const std::vector<deck::NodeDofs>& cards, const std::vector<deck::NodeGeometry>& geometry,
                      const char* what) {
  for (std::size_t i = 0; i < cards.size(); ++i)
    if (cards[i].node != geometry[i].node)
      throw InputError(at(cards[i].loc, 1), std::string(what) + " card for node " + std::to_string(cards[i].node) +
                                                " where node " + std::to_string(geometry[i].node) +
                                                " was expected (one card per node, in the nodal geometry order)");
}

// Tracks that coordinate numbers 1..n are each used exactly once.
class Numbering {
 public:
  Numbering(const char* kind, const char* limit_name, int n) : kind_(kind), limit_(limit_name), used_(n + 1) {}
  void use(int number, const SourceLoc& loc, const std::string& where) {
    if (number < 0) throw InputError(loc, std::string(kind_) + "-coordinate number " + std::to_string(number) + " is negative");
    if (number >= static_cast<int>(used_.size()))
      throw InputError(loc, std::string(kind_) + "-coordinate " + std::to_string(number) + " at " + where + " exceeds " +
                                limit_ + " = " + std::to_string(used_.size() - 1));
    auto& slot = used_[static_cast<std::size_t>(number)];
    if (!slot.empty())
      throw InputError(loc, std::string(kind_) + "-coordinate " + std::to_string(number) + " is used twice (" + slot +
                                " and " + where + ")");
    slot = where;
  }
  void check_complete(const SourceLoc& loc) const {
    for (std::size_t i = 1; i < used_.size(); ++i)
      if (used_[i].empty())
        throw InputError(loc, std::string(kind_) + "-coordinate " + std::to_string(i) + " is never assigned; " + limit_ +
                                  " = " + std::to_string(used_.size() - 1) + " requires numbers 1 through " +
                                  std::to_string(used_.size() - 1));
  }

 private:
  const char* kind_;
  const char* limit_;
  std::vector<std::string> used_;
};

}  // namespace

KinematicMap build_kinematic_map(const GeneratedBase& base, const deck::ComgenInput& c, Diagnostics& diags) {
  check_counts(c);
  const int n = base.ncon + base.nfree;
  KinematicMap m;
  const auto nnod = static_cast<std::size_t>(c.control.nnod);

  for (std::size_t i = 0; i < nnod; ++i) {
    const auto& g = c.geometry[i];
    if (g.node < 1) throw InputError(at(g.loc, 1), "node number " + std::to_string(g.node) + " must be positive");
    if (i > 0 && g.node <= c.geometry[i - 1].node)
      throw InputError(at(g.loc, 1), "nodal geometry cards must be in increasing node order: node " +
                                         std::to_string(g.node) + " follows node " +
                                         std::to_string(c.geometry[i - 1].node));
    m.index[g.node] = static_cast<int>(i);
    m.position.push_back({g.x, g.y, g.z});
  }
  check_node_order(c.constraints, c.geometry, "nodal constraint");
  check_node_order(c.p_coordinates, c.geometry, "nodal p-coordinate");
  check_node_order(c.u_coordinates, c.geometry, "nodal u-coordinate");
  for (const auto& card : c.constraints) {
    std::array<int, 6> flags{};
    for (int k = 0; k < 6; ++k) {
      int f = card.dof[static_cast<std::size_t>(k)];
      if (f != 0 && f != 1)
        throw InputError(at(card.loc, dof_column(k)), "constraint flag for " + node_dof(card.node, k) +
                                                          " must be 0 (free) or 1 (constrained), found " + std::to_string(f));
      flags[static_cast<std::size_t>(k)] = f;
    }
    m.constrained.push_back(flags);
  }
  auto is_constrained = [&](int node, int k) {
    return m.constrained[static_cast<std::size_t>(m.index.at(node))][static_cast<std::size_t>(k)] != 0;
  };

  // Rigid bodies: each node in at most one body; remember the slaves' masters.
  std::map<int, int> body_of;   // node -> body number
  std::map<int, int> master_of; // slave node -> master node
  for (const auto& rb : c.rigid_bodies) {
    if (!m.has(rb.master))
      throw InputError(at(rb.loc, 6), "master node " + std::to_string(rb.master) + " of rigid body " +
                                          std::to_string(rb.body) + " is not defined");
    if (static_cast<long>(rb.slaves.size()) != rb.nenod)
      throw InputError(at(rb.loc, 11), "rigid body " + std::to_string(rb.body) + " has NENOD = " +
                                           std::to_string(rb.nenod) + " but " + std::to_string(rb.slaves.size()) +
                                           " slave nodes");
    std::vector<int> members{rb.master};
    members.insert(members.end(), rb.slaves.begin(), rb.slaves.end());
    for (std::size_t s = 0; s < members.size(); ++s) {
      int node = members[s];
      // Slaves start in column 16; past the 13th they are on continuation cards (column unknown).
      int column = s == 0 ? 6 : (s <= 13 ? static_cast<int>(16 + 5 * (s - 1)) : 0);
      if (!m.has(node))
        throw InputError(at(rb.loc, column), "slave node " + std::to_string(node) + " of rigid body " +
                                                 std::to_string(rb.body) + " is not defined");
      auto [it, fresh] = body_of.emplace(node, rb.body);
      if (!fresh)
        throw InputError(at(rb.loc, column), "node " + std::to_string(node) + " is in rigid body " +
                                                 std::to_string(it->second) + " and rigid body " +
                                                 std::to_string(rb.body) + "; a node may belong to one rigid body only");
      if (s > 0) master_of[node] = rb.master;
    }
  }

  // Flexible modes: the p of each mode, and the shapes.
  Numbering p_numbers("p", "NCON+NFREE", n);
  std::map<int, int> p_of_mode;
  for (const auto& mp : c.modal_p) {
    if (p_of_mode.count(mp.mode))
      throw InputError(at(mp.loc, 1), "mode " + std::to_string(mp.mode) + " has two modal p-coordinate cards");
    p_numbers.use(mp.p, at(mp.loc, 6), "mode " + std::to_string(mp.mode));
    p_of_mode[mp.mode] = mp.p;
  }
  std::set<int> flexible_nodes;
  std::set<int> modes_seen;
  for (const auto& mode : c.modes) {
    if (!p_of_mode.count(mode.mode))
      throw InputError(at(mode.loc, 1), "mode " + std::to_string(mode.mode) + " has no modal p-coordinate card");
    if (!modes_seen.insert(mode.mode).second)
      throw InputError(at(mode.loc, 1), "mode " + std::to_string(mode.mode) + " is given twice");
    if (static_cast<long>(mode.shapes.size()) != mode.nenod)
      throw InputError(at(mode.loc, 6), "mode " + std::to_string(mode.mode) + " has NENOD = " +
                                            std::to_string(mode.nenod) + " but " + std::to_string(mode.shapes.size()) +
                                            " mode shape cards");
    for (const auto& sh : mode.shapes) {
      if (!m.has(sh.node))
        throw InputError(at(sh.loc, 1), "node " + std::to_string(sh.node) + " of mode " + std::to_string(mode.mode) +
                                            " is not defined");
      if (master_of.count(sh.node))
        throw InputError(at(sh.loc, 1), "node " + std::to_string(sh.node) + " is a slave of rigid body " +
                                            std::to_string(body_of.at(sh.node)) + " and cannot also be on flexible mode " +
                                            std::to_string(mode.mode));
      flexible_nodes.insert(sh.node);
    }
  }

  // Nodal p-coordinates.
  std::vector<std::array<int, 6>> nodal_p(nnod);
  for (std::size_t i = 0; i < nnod; ++i) {
    const auto& card = c.p_coordinates[i];
    for (int k = 0; k < 6; ++k) {
      int p = card.dof[static_cast<std::size_t>(k)];
      if (p == 0) continue;
      SourceLoc loc = at(card.loc, dof_column(k));
      if (is_constrained(card.node, k))
        throw InputError(loc, "p-coordinate " + std::to_string(p) + " is assigned to " + node_dof(card.node, k) +
                                  ", which is physically constrained");
      if (master_of.count(card.node))
        throw InputError(loc, "p-coordinate " + std::to_string(p) + " is assigned to " + node_dof(card.node, k) +
                                  ", but node " + std::to_string(card.node) + " is a slave of rigid body " +
                                  std::to_string(body_of.at(card.node)));
      p_numbers.use(p, loc, node_dof(card.node, k));
      nodal_p[i][static_cast<std::size_t>(k)] = p;
    }
  }
  SourceLoc n_loc = base.n_loc.card ? base.n_loc : base.loc;
  p_numbers.check_complete(n_loc);

  // Rows of T: first every node that is not a slave, then the slaves from their masters.
  m.t = Mat::Zero(6 * static_cast<Eigen::Index>(nnod), n);
  for (std::size_t i = 0; i < nnod; ++i)
    for (int k = 0; k < 6; ++k)
      if (int p = nodal_p[i][static_cast<std::size_t>(k)]) m.t(6 * static_cast<Eigen::Index>(i) + k, p - 1) += 1.0;
  for (const auto& mode : c.modes) {
    const int col = p_of_mode.at(mode.mode) - 1;
    for (const auto& sh : mode.shapes) {
      const Eigen::Index row0 = 6 * m.index.at(sh.node);
      for (int k = 0; k < 6; ++k) m.t(row0 + k, col) += sh.value[static_cast<std::size_t>(k)];
    }
  }
  for (const auto& [slave, master] : master_of) {
    const auto rs = m.where(slave), rm = m.where(master);
    const double rx = rs[0] - rm[0], ry = rs[1] - rm[1], rz = rs[2] - rm[2];
    const Mat tm = m.node_rows(master);
    Mat ts(6, n);
    // translation = master translation + theta x r; rotation = master rotation.
    ts.row(0) = tm.row(0) + (tm.row(4) * rz - tm.row(5) * ry);
    ts.row(1) = tm.row(1) + (tm.row(5) * rx - tm.row(3) * rz);
    ts.row(2) = tm.row(2) + (tm.row(3) * ry - tm.row(4) * rx);
    ts.bottomRows(3) = tm.bottomRows(3);
    m.t.middleRows(6 * m.index.at(slave), 6) = ts;
  }
  // A physical constraint holds its DOF at zero whatever the node is tied to.
  for (std::size_t i = 0; i < nnod; ++i)
    for (int k = 0; k < 6; ++k)
      if (m.constrained[i][static_cast<std::size_t>(k)]) m.t.row(6 * static_cast<Eigen::Index>(i) + k).setZero();

  // A free DOF tied to nothing cannot move: almost always a forgotten p-coordinate.
  for (std::size_t i = 0; i < nnod; ++i) {
    const int node = c.geometry[i].node;
    if (master_of.count(node) || flexible_nodes.count(node)) continue;
    for (int k = 0; k < 6; ++k)
      if (!m.constrained[i][static_cast<std::size_t>(k)] && nodal_p[i][static_cast<std::size_t>(k)] == 0)
        diags.warn(at(c.p_coordinates[i].loc, dof_column(k)),
                   node_dof(node, k) + " is unconstrained but has no p-coordinate, rigid body or mode; it is held fixed");
  }
  return m;
}

Mat build_u_map(const GeneratedBase& base, const deck::ComgenInput& c, const KinematicMap& m) {
  Numbering u_numbers("u", "NU", base.nu);
  Mat phi = Mat::Zero(base.nu, m.t.cols());
  for (std::size_t i = 0; i < c.u_coordinates.size(); ++i) {
    const auto& card = c.u_coordinates[i];
    for (int k = 0; k < 6; ++k) {
      int u = card.dof[static_cast<std::size_t>(k)];
      if (u == 0) continue;
      SourceLoc loc = at(card.loc, dof_column(k));
      if (m.constrained[i][static_cast<std::size_t>(k)])
        throw InputError(loc, "u-coordinate " + std::to_string(u) + " is assigned to " + node_dof(card.node, k) +
                                  ", which is physically constrained");
      u_numbers.use(u, loc, node_dof(card.node, k));
      phi.row(u - 1) = m.t.row(6 * static_cast<Eigen::Index>(i) + k);
    }
  }
  u_numbers.check_complete(base.nu_loc.card ? base.nu_loc : base.loc);
  return phi;
}

}  // namespace dynalist::model
