#include "app/display_units.h"

#include <cstring>

#include "core/length_unit.h"

namespace kosei {

namespace {

constexpr LengthUnit kUnits[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}};

}  // namespace

std::span<const LengthUnit> length_units() {
  return kUnits;
}

LengthUnit guess_length_unit(double height) {
  const FileLengthUnit guess = guess_file_length_unit(height);
  for (const LengthUnit& unit : kUnits)
    if (std::strcmp(unit.name, guess.name) == 0) return unit;
  return kUnits[0];
}

}  // namespace kosei
