// Units for display. Motion files carry no unit (core/base/length_unit.h guesses it from the
// actor's size); the viewer shows everyone in metres so that performers from different files
// appear at comparable sizes. The viewer's names for the core's unit table and guess.
#pragma once

#include <span>

#include "core/base/length_unit.h"

namespace kosei {

// A unit a file may be written in.
using LengthUnit = FileLengthUnit;

// Every unit the viewer knows: metres, centimetres, millimetres, inches.
inline std::span<const LengthUnit> length_units() {
  return file_length_units();
}

// The unit that makes a standing height of `height` file units closest to an adult's 1.7 m
// (compared on a log scale). Height <= 0 gives metres.
inline LengthUnit guess_length_unit(double height) {
  return guess_file_length_unit(height);
}

}  // namespace kosei
