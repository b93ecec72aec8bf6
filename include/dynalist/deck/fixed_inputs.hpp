// Decoded fixed-format cards: COMGEN (Section 3.4), TRAIN (3.5), wheelset force cards (3.6).
// Pure records with the card they came from; no physics here.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include "dynalist/core/location.hpp"

namespace dynalist::deck {

// ---- COMGEN (IGEN=1) ----
struct ComgenControl {  // (6I5)
  int nnod = 0, nmod = 0, nrig = 0, nwl = 0, nsprn = 0, nmas = 0;
  SourceLoc loc;
};
struct NodeGeometry {  // (I5,3F15.0)
  int node = 0;
  double x = 0, y = 0, z = 0;
  SourceLoc loc;
};
struct NodeDofs {  // (7I5): constraint flags, p numbers or u numbers for x,y,z,thx,thy,thz
  int node = 0;
  std::array<int, 6> dof{};
  SourceLoc loc;
};
struct ModalPCoordinate {  // (2I5)
  int mode = 0, p = 0;
  SourceLoc loc;
};
struct ModeShape {  // (I5,6F10.0)
  int node = 0;
  std::array<double, 6> value{};  // dx, dy, dz, thx, thy, thz
  SourceLoc loc;
};
struct FlexibleMode {  // Mode card (2I5,3F15.0) followed by NENOD mode shape cards
  int mode = 0, nenod = 0;
  double mass = 0, damping = 0, stiffness = 0;
  std::vector<ModeShape> shapes;
  SourceLoc loc;
};
struct RigidBody {  // (16I5): body, master, NENOD, slaves (continued on further 16I5 cards past 13)
  int body = 0, master = 0, nenod = 0;
  std::vector<int> slaves;
  SourceLoc loc;
};
struct WheelsetElement {  // (I5,5F10.0,24X,I1)
  int node = 0;
  double gauge = 0, radius = 0, cone_angle = 0, creep = 0, velocity = 0;
  bool update = false;
  SourceLoc loc;
};
struct SpringDamper {  // (5I5,2F15.0,24X,I1)
  int element = 0, n1 = 0, n2 = 0, nr = 0, ndir = 0;
  double stiffness = 0, damping = 0;
  bool update = false;
  SourceLoc loc;
};
struct NodalMass {  // (I5,6F10.0,14X,I1)
  int node = 0;
  std::array<double, 6> value{};  // Mx, My, Mz, Ixx, Iyy, Izz
  bool update = false;
  SourceLoc loc;
};
struct ComgenInput {
  ComgenControl control;
  std::vector<NodeGeometry> geometry;      // NNOD
  std::vector<NodeDofs> constraints;       // NNOD
  std::vector<NodeDofs> p_coordinates;     // NNOD
  std::vector<ModalPCoordinate> modal_p;   // NMOD
  std::vector<FlexibleMode> modes;         // NMOD
  std::vector<RigidBody> rigid_bodies;     // NRIG
  std::vector<WheelsetElement> wheelsets;  // NWL
  std::vector<SpringDamper> springs;       // NSPRN
  std::vector<NodalMass> masses;           // NMAS
  std::vector<NodeDofs> u_coordinates;     // NNOD
};

// ---- TRAIN (IGEN=2 truck, IGEN=3 car): one (F15.0,64X,I1) card per parameter ----
struct TrainParameter {
  double value = 0;
  bool update = false;
  SourceLoc loc;
};
struct TrainInput {
  bool car = false;  // IGEN=3
  std::optional<TrainParameter> car_wheel_base;  // IGEN=3 only
  TrainParameter truck_wheel_base;
  std::optional<TrainParameter> car_mass, car_inertia;  // IGEN=3 only
  TrainParameter truck_mass, truck_inertia, wheelset_mass, wheelset_inertia;
  TrainParameter truck_lateral_stiffness, truck_yaw_stiffness, truck_lateral_damping, truck_yaw_damping;
  TrainParameter wheelset_lateral_stiffness, wheelset_yaw_stiffness, wheelset_lateral_damping,
      wheelset_yaw_damping;
  WheelsetElement wheelset;  // (5X,5F10.0,24X,I1); node = 0
};

// ---- Wheelset force cards after SHAKE (I5,6F10.0) ----
struct WheelsetForceCard {
  int u = 0;  // system u-coordinate (1-based)
  double gauge = 0, radius = 0, cone_angle = 0, creep = 0, velocity = 0, distance = 0;
  bool lag_only = false;  // gauge, radius, cone and creep all blank
  SourceLoc loc;
};

}  // namespace dynalist::deck
