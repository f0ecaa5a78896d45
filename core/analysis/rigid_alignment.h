#pragma once
// Least-squares rigid alignment of two corresponding point sets (rotation + translation, no scaling,
// no reflection): the Kabsch/Umeyama solution R = V diag(1, 1, det(V Uᵀ)) Uᵀ from the SVD of the
// cross-covariance (Umeyama 1991, eq. 39-41, with c = 1).
#include <vector>

#include <Eigen/Core>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // proper rotation: RᵀR = I, det R = +1
  Vec3 translation = Vec3::Zero();

  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  // (this ∘ first)(p) = this(first(p)).
  RigidTransform after(const RigidTransform& first) const {
    return {rotation * first.rotation, rotation * first.translation + translation};
  }
};

// The proper rigid transform T minimizing Σ_k |T(source_k) − target_k|² (equal weights).
// Throws InvalidInputError when the sets differ in size or are empty.
RigidTransform fitRigidTransform(const std::vector<Vec3>& source, const std::vector<Vec3>& target);

// Applies T to every point in place.
void applyInPlace(const RigidTransform& transform, std::vector<Vec3>& points);

}  // namespace ms
