#include "core/analysis/morph.h"

#include <string>

#include "core/common/errors.h"

namespace ms {

std::vector<Vec3> morphPositions(const std::vector<Vec3>& from, const std::vector<Vec3>& to, double t) {
  if (from.size() != to.size()) {
    throw InvalidInputError("Morph: the surfaces have " + std::to_string(from.size()) + " and " +
                            std::to_string(to.size()) + " vertices; a morph needs one connectivity.");
  }
  std::vector<Vec3> out(from.size());
  // Written as (1 − t)·a + t·b (not a + t·(b − a)) so that t = 1 reproduces b bit for bit.
  for (std::size_t k = 0; k < from.size(); ++k) out[k] = (1.0 - t) * from[k] + t * to[k];
  return out;
}

}  // namespace ms
