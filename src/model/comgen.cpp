// COMGEN (IGEN=1): modal, wheelset, spring-damper and nodal-mass elements assembled through
// the kinematic map T, each as T_e^T [element] T_e, onto the matrices COMPO gave.
#include <cmath>
#include <string>

#include "dynalist/model/comgen.hpp"
#include "dynalist/model/comgen_kinematics.hpp"

namespace dynalist::model {
namespace {

SourceLoc at(SourceLoc loc, int column) {
  loc.column = column;
  return loc;
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Mat start_matrix(const Mat& given, int n, const char* name, const SourceLoc& loc) {
  if (given.size() == 0) return Mat::Zero(n, n);
  if (given.rows() != n || given.cols() != n)
    throw InputError(loc, std::string(name) + " is " + std::to_string(given.rows()) + " x " +
                              std::to_string(given.cols()) + " but NCON+NFREE = " + std::to_string(n));
  return given;
}

void add_wheelsets(const deck::ComgenInput& c, const KinematicMap& m, Mat& damp, Mat& stiff) {
  for (const auto& w : c.wheelsets) {
    if (!m.has(w.node))
      throw InputError(at(w.loc, 1), "wheelset node " + std::to_string(w.node) + " is not defined");
    const auto& fixed = m.constrained[static_cast<std::size_t>(m.index.at(w.node))];
    if (fixed[1] || fixed[5])
      throw InputError(at(w.loc, 1), "wheelset node " + std::to_string(w.node) +
                                         " is constrained in " + (fixed[1] ? "y" : "theta-z") +
                                         "; a wheelset moves laterally in y and yaws about z");
    if (w.velocity == 0.0) throw InputError(at(w.loc, 46), "wheelset velocity must not be zero");
    if (w.radius == 0.0) throw InputError(at(w.loc, 16), "wheelset radius must not be zero");
    const WheelsetTerms t = wheelset_terms(w.gauge, w.radius, w.cone_angle, w.creep, w.velocity);
    const Mat rows = m.node_rows(w.node);
    Mat g(2, rows.cols());
    g.row(0) = rows.row(1);  // y
    g.row(1) = rows.row(5);  // theta-z (yaw psi)
    Eigen::Matrix2d cw, kw;
    cw << t.c_yy, 0.0, 0.0, t.c_psipsi;
    kw << 0.0, t.k_ypsi, t.k_psiy, 0.0;  // row y column psi = k_ypsi
    damp += g.transpose() * cw * g;
    stiff += g.transpose() * kw * g;
  }
}

Vec3 spring_axis(const deck::SpringDamper& s, const KinematicMap& m) {
  const int axis = (s.ndir - 1) % 3;
  if (s.nr == 0) {
    Vec3 e{0, 0, 0};
    e[static_cast<std::size_t>(axis)] = 1.0;
    return e;
  }
  if (!m.has(s.nr))
    throw InputError(at(s.loc, 16), "reference node " + std::to_string(s.nr) + " of spring-damper element " +
                                        std::to_string(s.element) + " is not defined");
  if (s.n1 == 0 || s.n2 == 0)
    throw InputError(at(s.loc, 16), "spring-damper element " + std::to_string(s.element) +
                                        " has a reference node but is grounded; a local frame needs both N1 and N2");
  return spring_local_frame(m.where(s.n1), m.where(s.n2), m.where(s.nr), at(s.loc, 16))[static_cast<std::size_t>(axis)];
}

void add_springs(const deck::ComgenInput& c, const KinematicMap& m, Mat& damp, Mat& stiff,
                 std::vector<SpringFrame>& frames) {
  const Eigen::Index n = m.t.cols();
  for (const auto& s : c.springs) {
    const std::string el = "spring-damper element " + std::to_string(s.element);
    if (s.ndir < 1 || s.ndir > 6) throw InputError(at(s.loc, 21), el + ": NDIR must be 1 to 6, found " + std::to_string(s.ndir));
    if (s.n1 == 0 && s.n2 == 0) throw InputError(at(s.loc, 6), el + " connects no node (N1 = N2 = 0)");
    if (s.n1 != 0 && !m.has(s.n1)) throw InputError(at(s.loc, 6), el + ": node " + std::to_string(s.n1) + " is not defined");
    if (s.n2 != 0 && !m.has(s.n2)) throw InputError(at(s.loc, 11), el + ": node " + std::to_string(s.n2) + " is not defined");
    if (s.n1 == s.n2) throw InputError(at(s.loc, 11), el + " connects node " + std::to_string(s.n1) + " to itself");
    const Vec3 e = spring_axis(s, m);
    frames.push_back({s.element, s.nr != 0, e});
    // Relative displacement (or rotation) of N1 against N2 along the acting axis: g p.
    const Eigen::Index block = s.ndir <= 3 ? 0 : 3;
    Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(n);
    for (int k = 0; k < 3; ++k) {
      const double ek = e[static_cast<std::size_t>(k)];
      if (s.n1 != 0) g += ek * m.t.row(6 * m.index.at(s.n1) + block + k);
      if (s.n2 != 0) g -= ek * m.t.row(6 * m.index.at(s.n2) + block + k);
    }
    stiff += s.stiffness * g.transpose() * g;
    damp += s.damping * g.transpose() * g;
  }
}

void add_masses(const deck::ComgenInput& c, const KinematicMap& m, Mat& mass) {
  for (const auto& nm : c.masses) {
    if (!m.has(nm.node)) throw InputError(at(nm.loc, 1), "nodal mass node " + std::to_string(nm.node) + " is not defined");
    const Mat rows = m.node_rows(nm.node);
    Eigen::Matrix<double, 6, 1> d;
    for (int k = 0; k < 6; ++k) d(k) = nm.value[static_cast<std::size_t>(k)];
    mass += rows.transpose() * d.asDiagonal() * rows;
  }
}

}  // namespace

std::array<Vec3, 3> spring_local_frame(const Vec3& r1, const Vec3& r2, const Vec3& rr, const SourceLoc& loc) {
  const Vec3 d = minus(r1, r2);
  const double len = norm(d);
  const Vec3 v = minus(rr, r2);
  const double scale = std::max(len, norm(v));
  if (len == 0.0 || len <= 1e-12 * scale) throw InputError(loc, "nodes N1 and N2 coincide; no local x axis");
  const Vec3 x{d[0] / len, d[1] / len, d[2] / len};
  const double along = dot(v, x);
  Vec3 y{v[0] - along * x[0], v[1] - along * x[1], v[2] - along * x[2]};
  const double ylen = norm(y);
  if (ylen <= 1e-9 * scale) throw InputError(loc, "nodes N1, N2 and NR are co-linear; no local frame");
  y = {y[0] / ylen, y[1] / ylen, y[2] / ylen};
  return {x, y, cross(x, y)};
}

ComgenResult build_comgen(const GeneratedBase& base, const deck::ComgenInput& cards, Diagnostics& diags) {
  const int n = base.ncon + base.nfree;
  const SourceLoc n_loc = base.n_loc.card ? base.n_loc : base.loc;
  if (base.ncon < 0 || base.nfree < 0 || n < 1)
    throw InputError(n_loc, "COMGEN needs NCON >= 0, NFREE >= 0 and NCON+NFREE >= 1 (found NCON = " +
                                std::to_string(base.ncon) + ", NFREE = " + std::to_string(base.nfree) + ")");
  if (base.nu < 0) throw InputError(base.nu_loc.card ? base.nu_loc : base.loc, "NU must not be negative");

  ComgenResult r;
  const KinematicMap map = build_kinematic_map(base, cards, diags);
  ComponentModel& cm = r.model;
  cm.name = base.name;
  cm.nu = base.nu;
  cm.ncon = base.ncon;
  cm.nfree = base.nfree;
  cm.mass = start_matrix(base.mass, n, "AMASS", base.loc);
  cm.damping = start_matrix(base.damping, n, "DAMP", base.loc);
  cm.stiffness = start_matrix(base.stiffness, n, "STIFF", base.loc);

  // Modal mass, damping and stiffness on the diagonal at the mode's p (Section 3.4).
  for (const auto& mode : cards.modes) {
    int p = 0;
    for (const auto& mp : cards.modal_p)
      if (mp.mode == mode.mode) p = mp.p;
    cm.mass(p - 1, p - 1) += mode.mass;
    cm.damping(p - 1, p - 1) += mode.damping;
    cm.stiffness(p - 1, p - 1) += mode.stiffness;
  }
  add_wheelsets(cards, map, cm.damping, cm.stiffness);
  add_springs(cards, map, cm.damping, cm.stiffness, r.spring_frames);
  add_masses(cards, map, cm.mass);
  cm.phi = build_u_map(base, cards, map);
  r.nodal_map = map.t;
  return r;
}

}  // namespace dynalist::model
