// Minimum-jerk time profiles (Flash & Hogan 1985): the smooth point-to-point movement whose speed
// has one bell-shaped peak and is zero, with zero acceleration, at both ends. The demo generator
// joins its key poses with these profiles.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/base/math.h"

namespace kosei {

// Progress of a minimum-jerk movement at normalised time s: 10s^3 - 15s^4 + 6s^5, clamped to
// [0, 1] outside the movement. x(t) = x0 + (x1 - x0) * min_jerk(t / T).
inline double min_jerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

// d/ds of min_jerk: 30 s^2 (1 - s)^2, peak 1.875 at s = 0.5, zero outside [0, 1].
inline double min_jerk_rate(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double u = s * (1.0 - s);
  return 30.0 * u * u;
}

// Minimum-jerk progress on a delayed clock s^delay (delay >= 1): starts later and ends at the same
// time with zero speed, so a joint using it overlaps and follows one using plain min_jerk.
// delay == 1 is min_jerk itself.
inline double delayed_min_jerk(double s, double delay) {
  s = std::clamp(s, 0.0, 1.0);
  return min_jerk(delay == 1.0 ? s : std::pow(s, delay));
}

// A bump sin^2(pi s) on [0, 1]: zero with zero slope at both ends, 1 at s = 0.5, zero outside.
// Adding it to a movement changes only the inside of the segment, not its end poses or stops.
inline double smooth_bump(double s) {
  if (s <= 0.0 || s >= 1.0) return 0.0;
  const double b = std::sin(kPi * s);
  return b * b;
}

}  // namespace kosei
