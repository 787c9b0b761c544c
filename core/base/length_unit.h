// The length unit a motion file is written in, guessed from the figure's size. Motion files carry
// no unit: the demo and the salsa files are in metres, the Bandai files in centimetres, older BVH
// in inches. Core reports lengths in centimetres through this guess (contact_metrics.h); the
// viewer's display units (app/editor/display_units.h) delegate to it.
#pragma once

#include <span>

namespace kosei {

// A unit a file may be written in.
struct FileLengthUnit {
  const char* name;  // "m", "cm", "mm", "in"
  double metres_per_unit;
};

// Every unit kosei knows: metres, centimetres, millimetres, inches, in this order.
std::span<const FileLengthUnit> file_length_units();

// The unit that makes a standing height of `height` file units closest to an adult's 1.7 m
// (compared on a log scale). Height <= 0 or not finite gives metres.
FileLengthUnit guess_file_length_unit(double height);

// Centimetres per file unit under guess_file_length_unit(height).
double guessed_cm_per_unit(double height);

}  // namespace kosei
