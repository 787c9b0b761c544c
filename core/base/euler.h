// Euler angles: decomposing a rotation into intrinsic angles about a joint's BVH rotation axes.
//
// Convention (see core/base/math.h): the angles a0, a1, a2 about axes[0], axes[1], axes[2] compose
// as R = R_axes[0](a0) * R_axes[1](a1) * R_axes[2](a2), radians. The axes of one decomposition are
// distinct (Tait-Bryan for three axes); `count` (1 to 3) says how many leading axes are used.
#pragma once

#include <array>

#include "core/base/math.h"

namespace kosei {

using EulerAxes = std::array<Axis, 3>;
using EulerAngles = std::array<double, 3>;

// Angles (radians) about the first `count` axes whose composition is `q`.
// * count == 3: exact for every rotation; a0 and a2 lie in [-pi, pi], a1 in [-pi/2, pi/2]. At
// gimbal
//   lock (|a1| = pi/2) the split between a0 and a2 is not unique; a0 is then 0.
// * count == 2: exact when `q` is a rotation of that form; otherwise an approximation (a0 is read
//   from where q takes the axes[1] direction, a1 from where q^-1 takes the axes[0] direction).
//   Both angles lie in [-pi, pi].
// * count == 1: the twist of q about axes[0], in [-pi, pi]; exact for a rotation about that axis.
// Unused entries are 0. Precondition: 1 <= count <= 3, the used axes are distinct, |q| = 1.
EulerAngles euler_from_quat(const Quat& q, const EulerAxes& axes, int count);

// Like euler_from_quat(), but returns, among all angle sets that compose to `q`, the one closest to
// `previous` (smallest sum of squared differences): each angle may move by multiples of 2*pi, and
// for three axes (a0 + pi, pi - a1, a2 + pi) is considered as well. At gimbal lock a0 keeps the
// value of previous[0] and a2 takes the remainder, so angles do not jump there either.
EulerAngles euler_from_quat_near(const Quat& q, const EulerAxes& axes, int count,
                                 const EulerAngles& previous);

// Among the angle sets equivalent to `angles` (same rotation for the given count, as described
// for euler_from_quat_near()), the one closest to `previous`. Each returned angle differs from the
// corresponding previous angle by at most pi.
EulerAngles euler_closest(const EulerAngles& angles, const EulerAngles& previous, int count);

}  // namespace kosei
