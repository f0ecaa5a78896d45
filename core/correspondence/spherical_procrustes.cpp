#include "core/correspondence/spherical_procrustes.h"

#include <Eigen/SVD>
#include <cmath>

#include "core/common/errors.h"
#include "core/correspondence/sphere_geometry.h"

namespace ms {
namespace {

std::string nameOf(const std::vector<std::string>& names, int index, const char* kind) {
  if (index < static_cast<int>(names.size())) return std::string(kind) + " '" + names[index] + "'";
  return std::string(kind) + " " + std::to_string(index);
}

double rotationAngle(const Eigen::Matrix3d& r) {
  const double c = std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0);
  const Vec3 axis(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return std::atan2(axis.norm() / 2.0, c);
}

// Rotation of specimen `s` onto `targets` over the landmarks present in both.
Eigen::Matrix3d fitSpecimen(const std::vector<std::optional<Vec3>>& points, const std::vector<std::optional<Vec3>>& targets) {
  std::vector<Vec3> from, to;
  for (size_t j = 0; j < points.size(); ++j) {
    if (!points[j] || !targets[j]) continue;
    from.push_back(*points[j]);
    to.push_back(*targets[j]);
  }
  return bestRotation(from, to);
}

}  // namespace

bool hasTwoIndependentLandmarks(const std::vector<std::optional<Vec3>>& points) {
  const Vec3* first = nullptr;
  for (const auto& p : points) {
    if (!p) continue;
    if (!first) first = &*p;
    else if (first->cross(*p).norm() > 1e-6) return true;
  }
  return false;
}

namespace {

std::vector<std::optional<Vec3>> consensusOf(const SphericalLandmarkSets& sets, const std::vector<Eigen::Matrix3d>& rotations,
                                             const SphericalProcrustesOptions& options) {
  const size_t n = sets.front().size();
  std::vector<std::optional<Vec3>> consensus(n);
  for (size_t j = 0; j < n; ++j) {
    Vec3 sum = Vec3::Zero();
    for (size_t i = 0; i < sets.size(); ++i)
      if (sets[i][j]) sum += rotations[i] * *sets[i][j];
    if (sum.norm() < 1e-12)
      throw NumericalError("Spherical Procrustes: the aligned copies of " +
                           nameOf(options.landmarkNames, static_cast<int>(j), "landmark") +
                           " cancel out (they are spread evenly over the sphere), so it has no consensus.");
    consensus[j] = sum.normalized();
  }
  return consensus;
}

// Same landmark count everywhere, unit present landmarks (normalized in place), two independent
// landmarks per specimen, and every landmark present somewhere.
void requireUsableLandmarks(SphericalLandmarkSets& sets, const SphericalProcrustesOptions& options) {
  const size_t n = sets.front().size();
  for (size_t i = 0; i < sets.size(); ++i) {
    const std::string specimen = nameOf(options.specimenNames, static_cast<int>(i), "specimen");
    if (sets[i].size() != n)
      throw InvalidInputError("Spherical Procrustes: " + specimen + " has " + std::to_string(sets[i].size()) +
                              " landmarks, the first specimen " + std::to_string(n) + ".");
    for (size_t j = 0; j < n; ++j) {
      if (!sets[i][j]) continue;
      if (!sets[i][j]->allFinite() || std::abs(sets[i][j]->norm() - 1.0) > 1e-6)
        throw InvalidInputError("Spherical Procrustes: " + nameOf(options.landmarkNames, static_cast<int>(j), "landmark") +
                                " of " + specimen + " is not a unit vector on the sphere.");
      *sets[i][j] = sets[i][j]->normalized();
    }
    if (!hasTwoIndependentLandmarks(sets[i]))
      throw InvalidInputError("Spherical Procrustes: " + specimen +
                              " needs at least two present landmarks that are neither equal nor antipodal.");
  }
  for (size_t j = 0; j < n; ++j) {
    bool present = false;
    for (const auto& s : sets) present = present || s[j].has_value();
    if (!present)
      throw InvalidInputError("Spherical Procrustes: " + nameOf(options.landmarkNames, static_cast<int>(j), "landmark") +
                              " is missing in every specimen.");
  }
}

// Start: the most complete specimen (lowest index on ties) is the reference everyone is fitted to.
std::vector<Eigen::Matrix3d> initialRotations(const SphericalLandmarkSets& sets) {
  const size_t n = sets.front().size();
  size_t reference = 0;
  auto countPresent = [](const std::vector<std::optional<Vec3>>& s) {
    int c = 0;
    for (const auto& p : s) c += p.has_value();
    return c;
  };
  for (size_t i = 1; i < sets.size(); ++i)
    if (countPresent(sets[i]) > countPresent(sets[reference])) reference = i;
  std::vector<Eigen::Matrix3d> rotations(sets.size(), Eigen::Matrix3d::Identity());
  for (size_t i = 0; i < sets.size(); ++i) {
    std::vector<std::optional<Vec3>> common(n);
    for (size_t j = 0; j < n; ++j)
      if (sets[i][j] && sets[reference][j]) common[j] = sets[i][j];
    if (i != reference && hasTwoIndependentLandmarks(common)) rotations[i] = fitSpecimen(sets[i], sets[reference]);
  }
  return rotations;
}

// Alternates the rotation fits and the consensus until no rotation changes by more than the
// tolerance. Returns the iterations; `consensus` receives the last consensus.
int alternateFitsAndConsensus(const SphericalLandmarkSets& sets, std::vector<Eigen::Matrix3d>& rotations,
                              std::vector<std::optional<Vec3>>& consensus, const SphericalProcrustesOptions& options,
                              const Progress& progress) {
  consensus = consensusOf(sets, rotations, options);
  for (int iteration = 1; iteration <= options.maxIterations; ++iteration) {
    progress.step(std::min(1.0, iteration / 50.0), "spherical Procrustes");
    double largestChange = 0.0;
    for (size_t i = 0; i < sets.size(); ++i) {
      const Eigen::Matrix3d updated = fitSpecimen(sets[i], consensus);
      largestChange = std::max(largestChange, rotationAngle(updated * rotations[i].transpose()));
      rotations[i] = updated;
    }
    consensus = consensusOf(sets, rotations, options);
    if (largestChange <= options.tolerance) return iteration;
  }
  throw NumericalError("Spherical Procrustes did not converge in " + std::to_string(options.maxIterations) +
                       " iterations (tolerance " + std::to_string(options.tolerance) + " rad).");
}

// Canonical orientation: c_a -> +z, c_b into the xz half-plane with x > 0. Sets the two landmark
// indices in `result` and returns the global rotation.
Eigen::Matrix3d canonicalOrientation(const std::vector<std::optional<Vec3>>& consensus,
                                     SphericalProcrustesResult& result) {
  result.canonicalFirst = 0;
  result.canonicalSecond = -1;
  for (size_t j = 1; j < consensus.size(); ++j)
    if (consensus[0]->cross(*consensus[j]).norm() > 1e-6) {
      result.canonicalSecond = static_cast<int>(j);
      break;
    }
  Eigen::Matrix3d canonical = Eigen::Matrix3d::Identity();
  if (result.canonicalSecond < 0) {
    // Every consensus point is parallel to the first: only the first is fixed, by the smallest rotation.
    canonical = Eigen::Quaterniond::FromTwoVectors(*consensus[0], Vec3::UnitZ()).toRotationMatrix();
  } else {
    const Vec3 e3 = *consensus[0];
    const Vec3& b = *consensus[result.canonicalSecond];
    const Vec3 e1 = (b - b.dot(e3) * e3).normalized();
    canonical.row(0) = e1.transpose();
    canonical.row(1) = e3.cross(e1).transpose();
    canonical.row(2) = e3.transpose();
  }
  return canonical;
}

// The aligned landmarks and their geodesic residuals against the consensus: per specimen (mean),
// overall (mean) and the largest.
void measureResiduals(const SphericalLandmarkSets& sets, SphericalProcrustesResult& result) {
  const size_t n = result.consensus.size();
  result.aligned.assign(sets.size(), std::vector<std::optional<Vec3>>(n));
  result.specimenResidual.assign(sets.size(), 0.0);
  double total = 0.0;
  int count = 0;
  for (size_t i = 0; i < sets.size(); ++i) {
    double sum = 0.0;
    int present = 0;
    for (size_t j = 0; j < n; ++j) {
      if (!sets[i][j]) continue;
      const Vec3 p = (result.rotations[i] * *sets[i][j]).normalized();
      result.aligned[i][j] = p;
      const double d = sphere::geodesicDistance(p, result.consensus[j]);
      sum += d;
      ++present;
      result.maxResidual = std::max(result.maxResidual, d);
    }
    result.specimenResidual[i] = sum / present;
    total += sum;
    count += present;
  }
  result.residual = total / count;
}

}  // namespace

Eigen::Matrix3d bestRotation(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < from.size(); ++k) h += from[k] * to[k].transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixV() * d * svd.matrixU().transpose();
}

SphericalProcrustesResult alignSphericalLandmarks(const SphericalLandmarkSets& landmarks,
                                                  const SphericalProcrustesOptions& options, const Progress& progress) {
  if (landmarks.empty()) throw InvalidInputError("Spherical Procrustes needs at least one specimen.");
  SphericalLandmarkSets sets = landmarks;
  requireUsableLandmarks(sets, options);
  std::vector<Eigen::Matrix3d> rotations = initialRotations(sets);
  SphericalProcrustesResult result;
  std::vector<std::optional<Vec3>> consensus;
  result.iterations = alternateFitsAndConsensus(sets, rotations, consensus, options, progress);
  const Eigen::Matrix3d canonical = canonicalOrientation(consensus, result);
  for (auto& r : rotations) r = canonical * r;
  result.rotations = rotations;
  result.consensus.resize(consensus.size());
  for (size_t j = 0; j < consensus.size(); ++j) result.consensus[j] = (canonical * *consensus[j]).normalized();
  measureResiduals(sets, result);
  progress.step(1.0, "spherical Procrustes");
  return result;
}

}  // namespace ms
