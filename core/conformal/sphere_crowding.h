#pragma once
// Crowding of a spherical map: how much of the surface lands in parts of the sphere too small for
// the semilandmark sampling to see. A conformal map shrinks protrusions exponentially (limbs, tips),
// so a surface region can map to less than one sampling cell and get no semilandmark at all.
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct CrowdedRegion {
  int triangles = 0;
  int vertices = 0;
  double surfaceAreaShare = 0.0;  // of the whole surface's area
  double sphereArea = 0.0;        // of its image
  Vec3 boxMin = Vec3::Zero(), boxMax = Vec3::Zero();  // on the surface
};

struct SphereCrowding {
  int samplingLevel = 7;
  double cellArea = 0.0;                  // 4 pi / (20 4^L): one level-L icosphere triangle
  double smallestTriangleArea = 0.0;      // spherical area of the smallest image triangle
  int trianglesBelowCell = 0;             // image triangles smaller than one cell
  // Connected sets of image triangles smaller than a cell (sharing edges) whose whole image is
  // smaller than one cell, so at most one semilandmark falls there, while their surface would get
  // at least four at uniform density. Largest surface share first.
  std::vector<CrowdedRegion> unresolvedRegions;
  double unresolvedAreaShare = 0.0;       // their share of the surface's area
};

SphereCrowding measureSphereCrowding(const TriangleMesh& surface, const std::vector<Vec3>& sphere, int samplingLevel);

// The warning when unresolvedRegions is not empty (the share, the largest region's vertices and
// bounding box on the surface, what to do); empty otherwise.
std::string crowdingWarning(const SphereCrowding& crowding);

}  // namespace ms
