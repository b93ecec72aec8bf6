// The lateral wheelset element of docs/theory.md (creep forces, no gravitational stiffness).
#include <string>

#include "dynalist/model/builders.hpp"

namespace dynalist::model {

WheelsetTerms wheelset_terms(double gauge, double radius, double cone_angle, double creep, double velocity) {
  // Callers validate against the card; this guards programming errors only.
  if (velocity == 0.0 || radius == 0.0)
    throw NumericalError("wheelset", "velocity and rolling radius must be non-zero");
  const double l0 = 0.5 * gauge;  // half gauge, to the contact points
  WheelsetTerms t;
  t.c_yy = 2.0 * creep / velocity;
  t.c_psipsi = 2.0 * creep * l0 * l0 / velocity;
  t.k_ypsi = -2.0 * creep;
  t.k_psiy = 2.0 * creep * cone_angle * l0 / radius;
  return t;
}

}  // namespace dynalist::model
