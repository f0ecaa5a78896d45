#include "core/analysis/rigid_alignment.h"

#include <string>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "core/common/errors.h"

namespace ms {

RigidTransform fitRigidTransform(const std::vector<Vec3>& source, const std::vector<Vec3>& target) {
  if (source.size() != target.size() || source.empty()) {
    throw InvalidInputError("Rigid alignment needs two non-empty point sets of equal size (got " +
                            std::to_string(source.size()) + " and " + std::to_string(target.size()) + " points).");
  }
  const double n = static_cast<double>(source.size());
  Vec3 sourceCentroid = Vec3::Zero();
  Vec3 targetCentroid = Vec3::Zero();
  for (std::size_t k = 0; k < source.size(); ++k) {
    sourceCentroid += source[k];
    targetCentroid += target[k];
  }
  sourceCentroid /= n;
  targetCentroid /= n;
  // Cross-covariance H = Σ (s − s̄)(t − t̄)ᵀ.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < source.size(); ++k) {
    covariance.noalias() += (source[k] - sourceCentroid) * (target[k] - targetCentroid).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  // The sign correction turns the best orthogonal matrix into the best rotation (no reflection).
  Eigen::Vector3d signs(1.0, 1.0, (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0);
  RigidTransform result;
  result.rotation = v * signs.asDiagonal() * u.transpose();
  result.translation = targetCentroid - result.rotation * sourceCentroid;
  return result;
}

void applyInPlace(const RigidTransform& transform, std::vector<Vec3>& points) {
  for (Vec3& p : points) p = transform.apply(p);
}

}  // namespace ms
