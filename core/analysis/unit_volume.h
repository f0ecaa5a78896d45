#pragma once
// Size normalization: every specimen is scaled to unit enclosed volume, M' = M / ∛V(M)
// (Specht, Lebrun & Zollikofer 2007, sec. 2.4: "all surfaces were scaled to unit volume").
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct UnitVolumeScaling {
  double volume = 0.0;  // signed enclosed volume of the input (> 0 for a closed, outward surface)
  double scale = 1.0;   // 1 / ∛volume: multiply positions by this (about the origin) to get volume 1
};

// Signed enclosed volume of a closed surface given as positions + triangles (divergence theorem,
// tetrahedra to the vertex centroid). Positive for an outward-oriented closed surface.
double enclosedVolume(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

// Throws InvalidInputError (naming `what`, e.g. the specimen id) when the volume is not positive
// and finite: then the surface is open, inward-oriented or degenerate and cannot be normalized.
UnitVolumeScaling unitVolumeScaling(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                                    const std::string& what = "the surface");

// positions * scale (about the origin).
std::vector<Vec3> scaled(const std::vector<Vec3>& positions, double scale);

}  // namespace ms
