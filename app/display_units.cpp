#include "app/display_units.h"

#include <cmath>

namespace kosei {

namespace {

constexpr LengthUnit kUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};

}  // namespace

std::span<const LengthUnit> length_units() {
  return kUnits;
}

LengthUnit guess_length_unit(double height) {
  if (!(height > 0.0) || !std::isfinite(height)) return kUnits[0];
  LengthUnit best = kUnits[0];
  double best_error = INFINITY;
  for (const LengthUnit& unit : kUnits) {
    const double error = std::abs(std::log(height * unit.metres_per_unit / 1.7));
    if (error < best_error) {
      best_error = error;
      best = unit;
    }
  }
  return best;
}

}  // namespace kosei
