// Units for display. Motion files carry no unit: the demo and the salsa files are in metres, the
// Bandai files in centimetres, older BVH in inches. The viewer shows everyone in metres so that
// performers from different files appear at comparable sizes.
#pragma once

#include <span>

namespace kosei {

// A unit a file may be written in.
struct LengthUnit {
  const char* name;  // "m", "cm", "mm", "in"
  double metres_per_unit;
};

// Every unit the viewer knows: metres, centimetres, millimetres, inches.
std::span<const LengthUnit> length_units();

// The unit that makes a standing height of `height` file units closest to an adult's 1.7 m
// (compared on a log scale). Height <= 0 gives metres.
LengthUnit guess_length_unit(double height);

}  // namespace kosei
