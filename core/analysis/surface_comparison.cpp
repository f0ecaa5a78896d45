#include "core/analysis/surface_comparison.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "core/common/errors.h"

namespace ms {

std::vector<double> oneRingAreas(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  std::vector<double> areas(positions.size(), 0.0);
  for (const Triangle& t : triangles) {
    const double area = 0.5 * (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]).norm();
    for (int corner : t) areas[corner] += area;
  }
  return areas;
}

std::vector<Vec3> outwardVertexNormals(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  std::vector<Vec3> normals(positions.size(), Vec3::Zero());
  for (const Triangle& t : triangles) {
    const Vec3 n = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);  // |n| = 2·area
    for (int corner : t) normals[corner] += n;
  }
  for (std::size_t k = 0; k < normals.size(); ++k) {
    const double length = normals[k].norm();
    if (!(length > 0.0)) {
      throw InvalidInputError("Vertex " + std::to_string(k) + " of the reference surface has no defined normal "
                              "(its incident triangles are degenerate or cancel out).");
    }
    normals[k] /= length;
  }
  return normals;
}

SurfaceComparison compareSurfaces(const std::vector<Vec3>& surface, const std::vector<Vec3>& reference,
                                  const std::vector<Triangle>& triangles) {
  if (surface.size() != reference.size()) {
    throw InvalidInputError("Surface comparison: " + std::to_string(surface.size()) + " and " +
                            std::to_string(reference.size()) + " vertices; both surfaces need one connectivity.");
  }
  const std::vector<Vec3> normals = outwardVertexNormals(reference, triangles);
  const std::vector<double> areas = oneRingAreas(surface, triangles);
  const std::vector<double> referenceAreas = oneRingAreas(reference, triangles);
  SurfaceComparison result;
  result.normalDisplacement.resize(surface.size());
  result.tangentialDisplacement.resize(surface.size());
  result.logAreaRatio.resize(surface.size());
  for (std::size_t k = 0; k < surface.size(); ++k) {
    const Vec3 d = surface[k] - reference[k];
    const double normalPart = d.dot(normals[k]);
    result.normalDisplacement[k] = normalPart;
    result.tangentialDisplacement[k] = d - normalPart * normals[k];
    if (!(areas[k] > 0.0) || !(referenceAreas[k] > 0.0)) {
      throw InvalidInputError("Surface comparison: vertex " + std::to_string(k) + " has a zero 1-ring area (" +
                              std::to_string(areas[k]) + " vs reference " + std::to_string(referenceAreas[k]) +
                              "), so its log area ratio is undefined.");
    }
    result.logAreaRatio[k] = std::log(areas[k] / referenceAreas[k]);
  }
  return result;
}

}  // namespace ms
