#include "core/study/boundary_agreement.h"

#include <cmath>

namespace kosei {

BoundaryAgreement match_boundaries(std::span<const double> found, std::span<const double> reference,
                                   double tolerance) {
  BoundaryAgreement out;
  out.found = static_cast<int>(found.size());
  out.reference = static_cast<int>(reference.size());
  size_t i = 0, j = 0;
  while (i < found.size() && j < reference.size()) {
    if (std::abs(found[i] - reference[j]) <= tolerance) {
      ++out.matched;
      ++i;
      ++j;
    } else if (found[i] < reference[j]) {
      ++i;
    } else {
      ++j;
    }
  }
  return out;
}

}  // namespace kosei
