#include "core/base/euler.h"

#include <cmath>

namespace kosei {
namespace {

// Below this value of cos(a1) the three-axis decomposition is at gimbal lock: a0 and a2 rotate
// about the same axis, and the matrix entries that separate them are rounding noise.
constexpr double kGimbalCos = 1e-9;

int index(Axis a) {
  return static_cast<int>(a);
}

// +1 when (i, j) is a cyclic pair (X->Y, Y->Z, Z->X), -1 otherwise.
double parity(int i, int j) {
  return j == (i + 1) % 3 ? 1.0 : -1.0;
}

// Rotation matrix of `angle` about axis i.
Eigen::Matrix3d axis_matrix(int i, double angle) {
  return Eigen::AngleAxisd(angle, Vec3::Unit(i)).toRotationMatrix();
}

// R = R_i(a) R_j(b) R_k(c) with (i, j, k) a permutation of the axes. The entries used follow from
// writing out the product (Shoemake's and Day's derivations): column k of R gives a, then the
// remainder N = R_i(a)^T R = R_j(b) R_k(c) gives b from its column k and c from its row j. Taking b
// and c from N (not from R) keeps all three consistent even where cos(b) is tiny.
EulerAngles three_axis(const Eigen::Matrix3d& r, int i, int j, const double* preferred_a0) {
  const int k = 3 - i - j;
  const double s = parity(i, j);
  const double cos_b = std::hypot(r(i, i), r(i, j));
  double a = std::atan2(-s * r(j, k), r(k, k));
  if (cos_b < kGimbalCos) a = preferred_a0 != nullptr ? *preferred_a0 : 0.0;
  const Eigen::Matrix3d n = axis_matrix(i, a).transpose() * r;
  const double b = std::atan2(s * n(i, k), n(k, k));
  const double c = std::atan2(s * n(j, i), n(j, j));
  return {a, b, c};
}

// R = R_i(a) R_j(b): R_j(b) keeps axis j, so column j of R is R_i(a) e_j; R_i(a) keeps axis i, so
// row i of R is row i of R_j(b).
EulerAngles two_axis(const Eigen::Matrix3d& r, int i, int j) {
  const int k = 3 - i - j;
  const double s = parity(i, j);
  return {std::atan2(s * r(k, j), r(j, j)), std::atan2(s * r(i, k), r(i, i)), 0.0};
}

// The twist of q about axis i, in [-pi, pi].
EulerAngles one_axis(const Quat& q_in, int i) {
  const Quat q = q_in.w() < 0.0 ? Quat(-q_in.coeffs()) : q_in;
  return {2.0 * std::atan2(q.vec()[i], q.w()), 0.0, 0.0};
}

EulerAngles decompose(const Quat& q, const EulerAxes& axes, int count, const double* preferred_a0) {
  if (count <= 1) return one_axis(q, index(axes[0]));
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  if (count == 2) return two_axis(r, index(axes[0]), index(axes[1]));
  return three_axis(r, index(axes[0]), index(axes[1]), preferred_a0);
}

// `x` plus the multiple of 2*pi that brings it closest to `target`.
double wrap_near(double x, double target) {
  const double two_pi = 2.0 * kPi;
  return x + two_pi * std::round((target - x) / two_pi);
}

// Wraps each used angle next to `previous` and returns the summed squared distance.
double wrap_all(EulerAngles& angles, const EulerAngles& previous, int count) {
  double distance = 0.0;
  for (int i = 0; i < count; ++i) {
    angles[i] = wrap_near(angles[i], previous[i]);
    distance += (angles[i] - previous[i]) * (angles[i] - previous[i]);
  }
  return distance;
}

}  // namespace

EulerAngles euler_from_quat(const Quat& q, const EulerAxes& axes, int count) {
  return decompose(q, axes, count, nullptr);
}

EulerAngles euler_from_quat_near(const Quat& q, const EulerAxes& axes, int count,
                                 const EulerAngles& previous) {
  return euler_closest(decompose(q, axes, count, &previous[0]), previous, count);
}

EulerAngles euler_closest(const EulerAngles& angles, const EulerAngles& previous, int count) {
  EulerAngles best = angles;
  const double best_distance = wrap_all(best, previous, count);
  if (count < 3) return best;
  // R_i(a + pi) R_j(pi - b) R_k(c + pi) == R_i(a) R_j(b) R_k(c) for distinct axes i, j, k.
  EulerAngles flipped = {angles[0] + kPi, kPi - angles[1], angles[2] + kPi};
  return wrap_all(flipped, previous, count) < best_distance ? flipped : best;
}

}  // namespace kosei
