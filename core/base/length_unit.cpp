#include "core/base/length_unit.h"

#include <cmath>

namespace kosei {

namespace {

constexpr FileLengthUnit kUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};

}  // namespace

std::span<const FileLengthUnit> file_length_units() {
  return kUnits;
}

FileLengthUnit guess_file_length_unit(double height) {
  if (!(height > 0.0) || !std::isfinite(height)) return kUnits[0];
  FileLengthUnit best = kUnits[0];
  double best_error = INFINITY;
  for (const FileLengthUnit& unit : kUnits) {
    const double error = std::abs(std::log(height * unit.metres_per_unit / 1.7));
    if (error < best_error) {
      best_error = error;
      best = unit;
    }
  }
  return best;
}

double guessed_cm_per_unit(double height) {
  return 100.0 * guess_file_length_unit(height).metres_per_unit;
}

}  // namespace kosei
