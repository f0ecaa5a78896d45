#include "viz/views/view_pose.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>

#include "core/common/errors.h"

namespace ms::viz {
namespace {

const LabelledPoint* findLandmark(const std::vector<LabelledPoint>& landmarks, const std::string& name) {
  for (const LabelledPoint& l : landmarks) {
    if (l.label == name) return &l;
  }
  return nullptr;
}

Vec3 centroid(const std::vector<Vec3>& points) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points) sum += p;
  return points.empty() ? sum : Vec3(sum / static_cast<double>(points.size()));
}

// Eigenvectors of the scatter matrix, columns sorted by decreasing eigenvalue.
Eigen::Matrix3d principalAxes(const std::vector<Vec3>& points, const Vec3& centre) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) scatter += (p - centre) * (p - centre).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Matrix3d axes;
  for (int i = 0; i < 3; ++i) axes.col(i) = solver.eigenvectors().col(2 - i);
  return axes;
}

// The sign that makes `axis` point towards `target` (named landmark) or, without one, closest to
// the data axis `fallback`.
Vec3 oriented(const Vec3& axis, const std::optional<Vec3>& target, const Vec3& fallback) {
  const double s = target ? axis.dot(*target) : axis.dot(fallback);
  return s < 0.0 ? Vec3(-axis) : axis;
}

}  // namespace

std::vector<Vec3> Pose::apply(const std::vector<Vec3>& points) const {
  std::vector<Vec3> out(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = apply(points[i]);
  return out;
}

std::vector<Vec3> Pose::applyToVectors(const std::vector<Vec3>& vectors) const {
  std::vector<Vec3> out(vectors.size());
  for (std::size_t i = 0; i < vectors.size(); ++i) out[i] = rotation * vectors[i];
  return out;
}

Pose canonicalPose(const std::vector<Vec3>& surface, const std::vector<LabelledPoint>& landmarks, const PoseOptions& options) {
  Pose pose;
  pose.centre = centroid(surface);
  std::vector<Vec3> midplane;
  std::string names;
  for (const std::string& name : options.midplaneLandmarks) {
    if (const LabelledPoint* l = findLandmark(landmarks, name)) {
      midplane.push_back(l->position);
      names += (names.empty() ? "" : ", ") + name;
    }
  }
  auto direction = [&](const std::string& name) -> std::optional<Vec3> {
    const LabelledPoint* l = name.empty() ? nullptr : findLandmark(landmarks, name);
    if (l == nullptr) return std::nullopt;
    return l->position - pose.centre;
  };
  const std::optional<Vec3> anterior = direction(options.anteriorLandmark);
  const std::optional<Vec3> superior = direction(options.superiorLandmark);
  const Eigen::Matrix3d axes = principalAxes(surface, pose.centre);
  Vec3 x, y;
  if (midplane.size() >= 3) {
    const Vec3 c = centroid(midplane);
    // Plane normal: the least principal axis of the midplane landmarks.
    y = oriented(principalAxes(midplane, c).col(2), std::nullopt, Vec3::UnitY());
    // x: the surface's longest axis inside the plane.
    Vec3 inPlane = axes.col(0) - axes.col(0).dot(y) * y;
    if (inPlane.norm() < 1e-9) inPlane = axes.col(1) - axes.col(1).dot(y) * y;
    x = oriented(inPlane.normalized(), anterior, Vec3::UnitX());
    pose.basis = "midplane landmarks " + names;
  } else {
    x = oriented(axes.col(0), anterior, Vec3::UnitX());
    y = oriented(axes.col(1), std::nullopt, Vec3::UnitY());
    pose.basis = "principal axes";
  }
  Vec3 z = x.cross(y);
  if (superior && z.dot(*superior) < 0.0) {  // keep det = +1: turn about x
    y = -y;
    z = -z;
  }
  pose.rotation.row(0) = x.transpose();
  pose.rotation.row(1) = y.transpose();
  pose.rotation.row(2) = z.transpose();
  return pose;
}

PoseOptions poseOptions(const ResultsFolder& results) {
  PoseOptions options;
  for (const ResultsLandmark& l : results.landmarks) {
    if (l.midplane) options.midplaneLandmarks.push_back(l.name);
  }
  options.anteriorLandmark = results.anteriorLandmark;
  options.superiorLandmark = results.superiorLandmark;
  return options;
}

Eigen::Matrix3d sphereToSurfaceRotation(const std::vector<Vec3>& spherePositions, const std::vector<Vec3>& surface) {
  if (spherePositions.size() != surface.size() || surface.empty()) {
    throw InvalidInputError("The sphere has " + std::to_string(spherePositions.size()) + " vertices, the surface " +
                            std::to_string(surface.size()) + "; they must correspond one to one.");
  }
  const Vec3 c = centroid(surface);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < surface.size(); ++k) {
    const Vec3 d = surface[k] - c;
    const double dn = d.norm(), sn = spherePositions[k].norm();
    if (dn > 0.0 && sn > 0.0) h += (d / dn) * (spherePositions[k] / sn).transpose();
  }
  // Kabsch: R = U diag(1, 1, det(U Vᵀ)) Vᵀ maximizes Σ d_kᵀ R s_k.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

Eigen::Matrix3d gridFrame(const Pose& pose, const Eigen::Matrix3d& sphereToSurface,
                          const std::optional<std::pair<Vec3, Vec3>>& poleAxisNorthSouth) {
  const Eigen::Matrix3d posed = pose.rotation * sphereToSurface;
  if (!poleAxisNorthSouth) return posed;
  // Grid y: from south to north (posed frame); z: the posed +z made orthogonal to it.
  const Vec3 north = posed * poleAxisNorthSouth->first.normalized();
  const Vec3 south = posed * poleAxisNorthSouth->second.normalized();
  Vec3 y = north - south;
  if (y.norm() < 1e-9) throw InvalidInputError("The two pole landmarks coincide on the sphere; choose two distinct landmarks.");
  y.normalize();
  Vec3 z = Vec3::UnitZ() - y.z() * y;
  if (z.norm() < 1e-6) z = Vec3::UnitX() - y.x() * y;
  z.normalize();
  const Vec3 x = y.cross(z);
  Eigen::Matrix3d axes;  // rows: grid axes in posed coordinates
  axes.row(0) = x.transpose();
  axes.row(1) = y.transpose();
  axes.row(2) = z.transpose();
  return axes * posed;
}

CameraDirection cameraDirection(CameraPreset preset) {
  switch (preset) {
    case CameraPreset::Anterior:
      return {Vec3::UnitX(), Vec3::UnitZ()};
    case CameraPreset::Posterior:
      return {-Vec3::UnitX(), Vec3::UnitZ()};
    case CameraPreset::Left:
      return {Vec3::UnitY(), Vec3::UnitZ()};
    case CameraPreset::Right:
      return {-Vec3::UnitY(), Vec3::UnitZ()};
    case CameraPreset::Superior:
      return {Vec3::UnitZ(), Vec3::UnitX()};
    case CameraPreset::Inferior:
      return {-Vec3::UnitZ(), Vec3::UnitX()};
  }
  return {Vec3::UnitY(), Vec3::UnitZ()};
}

}  // namespace ms::viz
