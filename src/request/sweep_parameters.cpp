// The sweep's view of the deck: wheelset velocities, the default range, the parameters.
#include "dynalist/request/sweep_parameters.hpp"

#include <array>
#include <utility>

#include "dynalist/core/error.hpp"

namespace dynalist::request {
namespace {

// The TRAIN parameter cards in card order (the wheelset card is not a parameter).
template <class T>
std::vector<std::pair<std::string, T*>> train_fields(deck::TrainInput& t) {
  std::vector<std::pair<std::string, T*>> f;
  if (t.car_wheel_base) f.emplace_back("car_wheel_base", &*t.car_wheel_base);
  f.emplace_back("truck_wheel_base", &t.truck_wheel_base);
  if (t.car_mass) f.emplace_back("car_mass", &*t.car_mass);
  if (t.car_inertia) f.emplace_back("car_inertia", &*t.car_inertia);
  f.emplace_back("truck_mass", &t.truck_mass);
  f.emplace_back("truck_inertia", &t.truck_inertia);
  f.emplace_back("wheelset_mass", &t.wheelset_mass);
  f.emplace_back("wheelset_inertia", &t.wheelset_inertia);
  f.emplace_back("truck_lateral_stiffness", &t.truck_lateral_stiffness);
  f.emplace_back("truck_yaw_stiffness", &t.truck_yaw_stiffness);
  f.emplace_back("truck_lateral_damping", &t.truck_lateral_damping);
  f.emplace_back("truck_yaw_damping", &t.truck_yaw_damping);
  f.emplace_back("wheelset_lateral_stiffness", &t.wheelset_lateral_stiffness);
  f.emplace_back("wheelset_yaw_stiffness", &t.wheelset_yaw_stiffness);
  f.emplace_back("wheelset_lateral_damping", &t.wheelset_lateral_damping);
  f.emplace_back("wheelset_yaw_damping", &t.wheelset_yaw_damping);
  return f;
}

double first_velocity(const std::vector<deck::Case>& cases) {
  for (const auto& c : cases) {
    if (c.comgen && !c.comgen->wheelsets.empty()) return c.comgen->wheelsets.front().velocity;
    if (c.train) return c.train->wheelset.velocity;
  }
  return 0;
}

}  // namespace

void set_wheelset_velocity(std::vector<deck::Case>& cases, double v) {
  for (auto& c : cases) {
    if (c.comgen)
      for (auto& w : c.comgen->wheelsets) w.velocity = v;
    if (c.train) c.train->wheelset.velocity = v;
  }
}

bool has_wheelsets(const std::vector<deck::Case>& cases) {
  for (const auto& c : cases) {
    if (c.ntype != 1) continue;
    if (c.comgen && !c.comgen->wheelsets.empty()) return true;
    if (c.train) return true;
  }
  return false;
}

VelocityRange sweep_range(const deck::Deck& deck, VelocityRange given) {
  if (given.from != 0 || given.to != 0) return given;
  const double v0 = first_velocity(deck.cases);
  if (v0 <= 0) throw InputError(SourceLoc{deck.name, 0, 0}, "give --from and --to: the deck has no wheelset velocity");
  return {0.1 * v0, 2.0 * v0};
}

std::vector<DeckParameter> deck_parameters(const std::vector<deck::Case>& cases) {
  static const std::array<const char*, 6> mass_names{"Mx", "My", "Mz", "Ixx", "Iyy", "Izz"};
  std::vector<DeckParameter> out;
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const deck::Case& c = cases[ci];
    if (c.ntype != 1) continue;
    const std::string prefix = "case " + std::to_string(ci + 1) + " ";
    if (c.comgen) {
      for (std::size_t s = 0; s < c.comgen->springs.size(); ++s) {
        const auto& sp = c.comgen->springs[s];
        const std::string el = prefix + "spring " + std::to_string(sp.element);
        if (sp.stiffness != 0.0)
          out.push_back({el + " stiffness", static_cast<int>(ci), DeckParameter::Kind::spring_stiffness,
                         static_cast<int>(s), 0, sp.stiffness});
        if (sp.damping != 0.0)
          out.push_back({el + " damping", static_cast<int>(ci), DeckParameter::Kind::spring_damping,
                         static_cast<int>(s), 0, sp.damping});
      }
      for (std::size_t mi = 0; mi < c.comgen->masses.size(); ++mi) {
        const auto& m = c.comgen->masses[mi];
        for (int f = 0; f < 6; ++f)
          if (m.value[static_cast<std::size_t>(f)] != 0.0)
            out.push_back({prefix + "node " + std::to_string(m.node) + " mass " + mass_names[static_cast<std::size_t>(f)],
                           static_cast<int>(ci), DeckParameter::Kind::nodal_mass, static_cast<int>(mi), f,
                           m.value[static_cast<std::size_t>(f)]});
      }
    }
    if (c.train) {
      deck::TrainInput t = *c.train;
      auto fields = train_fields<deck::TrainParameter>(t);
      for (std::size_t k = 0; k < fields.size(); ++k)
        if (fields[k].second->value != 0.0)
          out.push_back({prefix + fields[k].first, static_cast<int>(ci), DeckParameter::Kind::train, static_cast<int>(k), 0,
                         fields[k].second->value});
    }
  }
  return out;
}

double& parameter_ref(std::vector<deck::Case>& cases, const DeckParameter& p) {
  deck::Case& c = cases.at(static_cast<std::size_t>(p.case_index));
  const auto r = static_cast<std::size_t>(p.record);
  switch (p.kind) {
    case DeckParameter::Kind::spring_stiffness: return c.comgen.value().springs.at(r).stiffness;
    case DeckParameter::Kind::spring_damping: return c.comgen.value().springs.at(r).damping;
    case DeckParameter::Kind::nodal_mass: return c.comgen.value().masses.at(r).value.at(static_cast<std::size_t>(p.field));
    case DeckParameter::Kind::train: break;
  }
  return train_fields<deck::TrainParameter>(c.train.value()).at(r).second->value;
}

}  // namespace dynalist::request
