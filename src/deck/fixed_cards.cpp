// COMGEN (Section 3.4), TRAIN (3.5) and wheelset force (3.6) cards, in the manual's order.
#include "fixed_cards.hpp"

#include <cmath>

#include "dynalist/deck/fortran_fields.hpp"
#include "dynalist/deck/namelist.hpp"

namespace dynalist::deck::detail {

namespace {

std::string cards_word(long n) { return std::to_string(n) + (n == 1 ? " more card" : " more cards"); }

int as_int(const Field& f) { return static_cast<int>(f.value); }

SourceLoc card_loc(const CardStream& in, const Card& c) { return SourceLoc{in.deck(), c.number, 1}; }

// Counts that size what follows must be sane before we loop over them.
long checked_count(const CardStream& in, const Card& c, const Field& f, const std::string& kind,
                   const std::string& name, const SizeLimits& limits) {
  const long n = static_cast<long>(f.value);
  if (n < 0 || n > limits.max_dimension)
    throw InputError(SourceLoc{in.deck(), c.number, f.column},
                     kind + ": " + name + " = " + std::to_string(n) + " must be between 0 and " +
                         std::to_string(limits.max_dimension));
  return n;
}

bool update_code(const Field& f) { return f.value == 1.0; }

NodeDofs read_dofs(CardStream& in, const std::string& what, long remaining, const std::string& kind,
                   const std::string& prefix) {
  const Card& c = in.take(what, remaining);
  const std::vector<std::string> names = {"N", prefix + "X", prefix + "Y", prefix + "Z",
                                          prefix + "THX", prefix + "THY", prefix + "THZ"};
  const auto f = decode_fields(c, "(7I5)", in.deck(), names, kind, in.diags());
  NodeDofs d;
  d.node = as_int(f[0]);
  for (int k = 0; k < 6; ++k) d.dof[static_cast<std::size_t>(k)] = as_int(f[static_cast<std::size_t>(k) + 1]);
  d.loc = card_loc(in, c);
  return d;
}

WheelsetElement wheelset_from(const std::vector<Field>& f, std::size_t first, const Field& update) {
  WheelsetElement w;
  w.gauge = f[first].value;
  w.radius = f[first + 1].value;
  w.cone_angle = f[first + 2].value;
  w.creep = f[first + 3].value;
  w.velocity = f[first + 4].value;
  w.update = update_code(update);
  return w;
}

}  // namespace

const Card& CardStream::take(const std::string& what, long remaining) {
  if (index_ >= cards_.size()) {
    throw InputError(end_of_deck(cards_, deck_),
                     "deck ends before the " + what + " cards (expected " + cards_word(remaining) + ")");
  }
  const Card& c = cards_[index_];
  if (auto ns = namelist_start(c))
    throw InputError(SourceLoc{deck_, c.number, ns->column},
                     "expected a " + what + " card, found namelist $" + ns->group + " (" + cards_word(remaining) +
                         " needed)");
  ++index_;
  return c;
}

ComgenInput read_comgen(CardStream& in, const SizeLimits& limits) {
  ComgenInput g;
  {
    const Card& c = in.take("COMGEN control", 1);
    const auto f = decode_fields(c, "(6I5)", in.deck(), {"NNOD", "NMOD", "NRIG", "NWL", "NSPRN", "NMAS"},
                                 "COMGEN control card", in.diags());
    const std::string k = "COMGEN control card";
    g.control.nnod = static_cast<int>(checked_count(in, c, f[0], k, "NNOD", limits));
    g.control.nmod = static_cast<int>(checked_count(in, c, f[1], k, "NMOD", limits));
    g.control.nrig = static_cast<int>(checked_count(in, c, f[2], k, "NRIG", limits));
    g.control.nwl = static_cast<int>(checked_count(in, c, f[3], k, "NWL", limits));
    g.control.nsprn = static_cast<int>(checked_count(in, c, f[4], k, "NSPRN", limits));
    g.control.nmas = static_cast<int>(checked_count(in, c, f[5], k, "NMAS", limits));
    g.control.loc = card_loc(in, c);
  }
  const ComgenControl& n = g.control;
  for (int k = 0; k < n.nnod; ++k) {
    const Card& c = in.take("COMGEN nodal geometry", n.nnod - k);
    const auto f =
        decode_fields(c, "(I5,3F15.0)", in.deck(), {"N", "X", "Y", "Z"}, "COMGEN nodal geometry card", in.diags());
    g.geometry.push_back(NodeGeometry{as_int(f[0]), f[1].value, f[2].value, f[3].value, card_loc(in, c)});
  }
  for (int k = 0; k < n.nnod; ++k)
    g.constraints.push_back(
        read_dofs(in, "COMGEN nodal constraint", n.nnod - k, "COMGEN nodal constraint card", "C"));
  for (int k = 0; k < n.nnod; ++k)
    g.p_coordinates.push_back(
        read_dofs(in, "COMGEN nodal p-coordinate", n.nnod - k, "COMGEN nodal p-coordinate card", "P"));
  for (int k = 0; k < n.nmod; ++k) {
    const Card& c = in.take("COMGEN modal p-coordinate", n.nmod - k);
    const auto f = decode_fields(c, "(2I5)", in.deck(), {"M", "PM"}, "COMGEN modal p-coordinate card", in.diags());
    g.modal_p.push_back(ModalPCoordinate{as_int(f[0]), as_int(f[1]), card_loc(in, c)});
  }
  for (int k = 0; k < n.nmod; ++k) {
    const Card& c = in.take("COMGEN mode", n.nmod - k);
    const auto f = decode_fields(c, "(2I5,3F15.0)", in.deck(), {"M", "NENOD", "MASS", "DAMPING", "STIFFNESS"},
                                 "COMGEN mode card", in.diags());
    FlexibleMode m;
    m.mode = as_int(f[0]);
    m.nenod = static_cast<int>(checked_count(in, c, f[1], "COMGEN mode card", "NENOD", limits));
    m.mass = f[2].value;
    m.damping = f[3].value;
    m.stiffness = f[4].value;
    m.loc = card_loc(in, c);
    for (int s = 0; s < m.nenod; ++s) {
      const Card& sc = in.take("COMGEN mode shape", m.nenod - s);
      const auto sf = decode_fields(sc, "(I5,6F10.0)", in.deck(), {"N", "DX", "DY", "DZ", "THX", "THY", "THZ"},
                                    "COMGEN mode shape card", in.diags());
      ModeShape shape;
      shape.node = as_int(sf[0]);
      for (std::size_t q = 0; q < 6; ++q) shape.value[q] = sf[q + 1].value;
      shape.loc = card_loc(in, sc);
      m.shapes.push_back(shape);
    }
    g.modes.push_back(std::move(m));
  }
  for (int k = 0; k < n.nrig; ++k) {
    const Card& c = in.take("COMGEN rigid body", n.nrig - k);
    std::vector<std::string> names = {"BODY", "MASTER", "NENOD"};
    for (int s = 1; s <= 13; ++s) names.push_back("SLAVE" + std::to_string(s));
    const auto f = decode_fields(c, "(16I5)", in.deck(), names, "COMGEN rigid body card", in.diags());
    RigidBody r;
    r.body = as_int(f[0]);
    r.master = as_int(f[1]);
    r.nenod = static_cast<int>(checked_count(in, c, f[2], "COMGEN rigid body card", "NENOD", limits));
    r.loc = card_loc(in, c);
    for (int s = 0; s < r.nenod && s < 13; ++s) r.slaves.push_back(as_int(f[static_cast<std::size_t>(s) + 3]));
    // More than 13 slaves continue on further (16I5) cards.
    while (static_cast<int>(r.slaves.size()) < r.nenod) {
      const long left = r.nenod - static_cast<long>(r.slaves.size());
      const Card& cc = in.take("COMGEN rigid body continuation", (left + 15) / 16);
      std::vector<std::string> more;
      for (int s = 1; s <= 16; ++s) more.push_back("SLAVE" + std::to_string(static_cast<int>(r.slaves.size()) + s));
      const auto cf = decode_fields(cc, "(16I5)", in.deck(), more, "COMGEN rigid body continuation card", in.diags());
      for (std::size_t s = 0; s < 16 && static_cast<int>(r.slaves.size()) < r.nenod; ++s)
        r.slaves.push_back(as_int(cf[s]));
    }
    g.rigid_bodies.push_back(std::move(r));
  }
  for (int k = 0; k < n.nwl; ++k) {
    const Card& c = in.take("COMGEN wheelset", n.nwl - k);
    const auto f = decode_fields(c, "(I5,5F10.0,24X,I1)", in.deck(),
                                 {"N", "GAUGE", "RADIUS", "CONE", "CREEP", "VELOCITY", "UPDATE"},
                                 "COMGEN wheelset card", in.diags());
    WheelsetElement w = wheelset_from(f, 1, f[6]);
    w.node = as_int(f[0]);
    w.loc = card_loc(in, c);
    g.wheelsets.push_back(w);
  }
  for (int k = 0; k < n.nsprn; ++k) {
    const Card& c = in.take("COMGEN spring-damper", n.nsprn - k);
    const auto f =
        decode_fields(c, "(5I5,2F15.0,24X,I1)", in.deck(), {"ELEMENT", "N1", "N2", "NR", "NDIR", "SP", "DA", "UPDATE"},
                      "spring-damper card", in.diags());
    g.springs.push_back(SpringDamper{as_int(f[0]), as_int(f[1]), as_int(f[2]), as_int(f[3]), as_int(f[4]),
                                     f[5].value, f[6].value, update_code(f[7]), card_loc(in, c)});
  }
  for (int k = 0; k < n.nmas; ++k) {
    const Card& c = in.take("COMGEN nodal mass", n.nmas - k);
    const auto f =
        decode_fields(c, "(I5,6F10.0,14X,I1)", in.deck(), {"N", "MX", "MY", "MZ", "IXX", "IYY", "IZZ", "UPDATE"},
                      "COMGEN nodal mass card", in.diags());
    NodalMass m;
    m.node = as_int(f[0]);
    for (std::size_t q = 0; q < 6; ++q) m.value[q] = f[q + 1].value;
    m.update = update_code(f[7]);
    m.loc = card_loc(in, c);
    g.masses.push_back(m);
  }
  for (int k = 0; k < n.nnod; ++k)
    g.u_coordinates.push_back(
        read_dofs(in, "COMGEN nodal u-coordinate", n.nnod - k, "COMGEN nodal u-coordinate card", "U"));
  return g;
}

TrainInput read_train(CardStream& in, bool car) {
  TrainInput t;
  t.car = car;
  // Section 3.5 order; the three car-body cards are left out for the truck (IGEN=2).
  struct Slot {
    const char* name;
    bool car_only;
  };
  static const Slot slots[] = {
      {"car wheel base", true},          {"truck wheel base", false},         {"car mass", true},
      {"car inertia", true},             {"truck mass", false},               {"truck yaw inertia", false},
      {"wheelset mass", false},          {"wheelset yaw inertia", false},     {"truck lateral stiffness", false},
      {"truck yaw stiffness", false},    {"truck lateral damping", false},    {"truck yaw damping", false},
      {"wheelset lateral stiffness", false}, {"wheelset yaw stiffness", false}, {"wheelset lateral damping", false},
      {"wheelset yaw damping", false}};
  std::vector<TrainParameter> got;
  long total = car ? 17 : 14;  // parameter cards + the wheelset card
  for (const Slot& s : slots) {
    if (s.car_only && !car) continue;
    const Card& c = in.take(std::string("TRAIN ") + s.name, total);
    --total;
    const auto f = decode_fields(c, "(F15.0,64X,I1)", in.deck(), {"VALUE", "UPDATE"},
                                 std::string("TRAIN ") + s.name + " card", in.diags());
    got.push_back(TrainParameter{f[0].value, update_code(f[1]), card_loc(in, c)});
  }
  std::size_t k = 0;
  if (car) t.car_wheel_base = got[k++];
  t.truck_wheel_base = got[k++];
  if (car) {
    t.car_mass = got[k++];
    t.car_inertia = got[k++];
  }
  t.truck_mass = got[k++];
  t.truck_inertia = got[k++];
  t.wheelset_mass = got[k++];
  t.wheelset_inertia = got[k++];
  t.truck_lateral_stiffness = got[k++];
  t.truck_yaw_stiffness = got[k++];
  t.truck_lateral_damping = got[k++];
  t.truck_yaw_damping = got[k++];
  t.wheelset_lateral_stiffness = got[k++];
  t.wheelset_yaw_stiffness = got[k++];
  t.wheelset_lateral_damping = got[k++];
  t.wheelset_yaw_damping = got[k++];
  const Card& c = in.take("TRAIN wheelset", 1);
  const auto f =
      decode_fields(c, "(5X,5F10.0,24X,I1)", in.deck(), {"GAUGE", "RADIUS", "CONE", "CREEP", "VELOCITY", "UPDATE"},
                    "TRAIN wheelset card", in.diags());
  t.wheelset = wheelset_from(f, 0, f[5]);
  t.wheelset.loc = card_loc(in, c);
  return t;
}

std::vector<WheelsetForceCard> read_wheelset_forces(CardStream& in, long count) {
  std::vector<WheelsetForceCard> out;
  for (long k = 0; k < count; ++k) {
    const Card& c = in.take("SHAKE wheelset", count - k);
    const auto f =
        decode_fields(c, "(I5,6F10.0)", in.deck(), {"U", "GAUGE", "RADIUS", "CONE", "CREEP", "VELOCITY", "DISTANCE"},
                      "SHAKE wheelset card", in.diags());
    WheelsetForceCard w;
    w.u = as_int(f[0]);
    w.gauge = f[1].value;
    w.radius = f[2].value;
    w.cone_angle = f[3].value;
    w.creep = f[4].value;
    w.velocity = f[5].value;
    w.distance = f[6].value;
    w.lag_only = f[1].blank && f[2].blank && f[3].blank && f[4].blank;
    w.loc = card_loc(in, c);
    out.push_back(w);
  }
  return out;
}

}  // namespace dynalist::deck::detail
