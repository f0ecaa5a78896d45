#include "app/gui/annotation/landmark_proposal.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "core/common/errors.h"
#include "core/mesh/triangle_bvh.h"

namespace ms::gui {
namespace {

struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 apply(const Vec3& p) const { return scale * (rotation * p) + translation; }
};

std::vector<Vec3> strided(const std::vector<Vec3>& vertices, int count) {
  const size_t step = std::max<size_t>(1, vertices.size() / static_cast<size_t>(std::max(count, 1)));
  std::vector<Vec3> result;
  for (size_t i = 0; i < vertices.size(); i += step) result.push_back(vertices[i]);
  return result;
}

struct Frame {
  Vec3 centre = Vec3::Zero();
  double radius = 1.0;  // RMS distance from the centre
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: principal axes, largest variance first
};

Frame frameOf(const std::vector<Vec3>& points) {
  Frame f;
  for (const Vec3& p : points) f.centre += p;
  f.centre /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) covariance += (p - f.centre) * (p - f.centre).transpose();
  covariance /= static_cast<double>(points.size());
  f.radius = std::sqrt(std::max(covariance.trace(), 1e-300));
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  for (int k = 0; k < 3; ++k) f.axes.col(k) = solver.eigenvectors().col(2 - k);
  if (f.axes.determinant() < 0) f.axes.col(2) *= -1.0;
  return f;
}

// Umeyama (1991) similarity: minimizes sum |s R a_k + t - b_k|^2 (eq. 40-42).
Similarity fitSimilarity(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  Vec3 ma = Vec3::Zero(), mb = Vec3::Zero();
  for (size_t k = 0; k < a.size(); ++k) {
    ma += a[k];
    mb += b[k];
  }
  ma /= static_cast<double>(a.size());
  mb /= static_cast<double>(b.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double varianceA = 0.0;
  for (size_t k = 0; k < a.size(); ++k) {
    covariance += (b[k] - mb) * (a[k] - ma).transpose();
    varianceA += (a[k] - ma).squaredNorm();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1.0;
  Similarity s;
  s.rotation = svd.matrixU() * d * svd.matrixV().transpose();
  s.scale = varianceA > 0 ? (svd.singularValues().asDiagonal() * d).trace() / varianceA : 1.0;
  s.translation = mb - s.scale * s.rotation * ma;
  return s;
}

// ICP from `start`: returns the refined transform and the RMS closest-point distance.
std::pair<Similarity, double> icp(const std::vector<Vec3>& sample, const TriangleBvh& target, Similarity start,
                                  int iterations, const Progress& progress) {
  Similarity current = start;
  double rms = 0.0;
  std::vector<Vec3> moved(sample.size()), closest(sample.size());
  for (int it = 0; it < iterations; ++it) {
    progress.step(static_cast<double>(it) / iterations, "aligning surfaces");
    double sum = 0.0;
    for (size_t k = 0; k < sample.size(); ++k) {
      moved[k] = current.apply(sample[k]);
      const TriangleHit hit = target.closest(moved[k]);
      closest[k] = hit.point;
      sum += hit.squaredDistance;
    }
    rms = std::sqrt(sum / static_cast<double>(sample.size()));
    const Similarity step = fitSimilarity(moved, closest);
    current = {step.scale * current.scale, step.rotation * current.rotation, step.apply(current.translation)};
  }
  return {current, rms};
}

}  // namespace

ProposalResult proposeByAlignment(const TriangleMesh& source, const SpecimenPoints& sourcePoints, const TriangleMesh& target,
                                  const ProposalOptions& options, const Progress& progress) {
  if (source.vertices.empty() || target.vertices.empty() || target.triangles.empty())
    throw InvalidInputError("Proposing landmarks needs two non-empty surfaces.");
  if (placedCount(sourcePoints) == 0) throw InvalidInputError("The annotated specimen has no landmark to carry over.");
  const std::vector<Vec3> sample = strided(source.vertices, options.samplePoints);
  const Frame from = frameOf(source.vertices), to = frameOf(target.vertices);
  const TriangleBvh tree(target);
  // Principal axes fix the pose up to the signs of two axes (the third follows for a rotation):
  // try the four, keep the one ICP brings closest.
  std::pair<Similarity, double> best{{}, std::numeric_limits<double>::infinity()};
  const int coarse = std::max(3, options.iterations / 3);
  for (int signs = 0; signs < 4; ++signs) {
    const Eigen::Vector3d flip((signs & 1) ? -1.0 : 1.0, (signs & 2) ? -1.0 : 1.0, ((signs & 1) != 0) != ((signs & 2) != 0) ? -1.0 : 1.0);
    Similarity start;
    start.rotation = to.axes * flip.asDiagonal() * from.axes.transpose();
    start.scale = to.radius / from.radius;
    start.translation = to.centre - start.scale * start.rotation * from.centre;
    const auto candidate = icp(sample, tree, start, coarse, progress.sub(0.1 * signs, 0.1 * (signs + 1)));
    if (candidate.second < best.second) best = candidate;
  }
  const auto refined = icp(sample, tree, best.first, options.iterations, progress.sub(0.4, 0.95));
  ProposalResult result;
  result.rmsDistance = refined.second;
  result.scale = refined.first.scale;
  result.points.resize(sourcePoints.size());
  for (size_t i = 0; i < sourcePoints.size(); ++i) {
    if (!sourcePoints[i].present()) continue;
    const TriangleHit hit = tree.closest(refined.first.apply(sourcePoints[i].position));
    result.points[i] = {PointState::Proposed, {hit.triangle, hit.barycentric}, hit.point};
  }
  progress.step(1.0, "aligning surfaces");
  return result;
}

SphereProposalResult proposeThroughSphere(const TriangleMesh& surface, const std::vector<Vec3>& surfaceOnSphere,
                                          const std::vector<std::optional<Vec3>>& consensus,
                                          const SpecimenPoints& guesses) {
  if (surfaceOnSphere.size() != surface.vertices.size() || surface.triangles.empty())
    throw InvalidInputError("Proposing through the sphere needs the surface's spherical map (one point per vertex).");
  if (consensus.size() != guesses.size())
    throw InvalidInputError("The analysis' consensus has " + std::to_string(consensus.size()) +
                            " landmarks, the specimen's template " + std::to_string(guesses.size()) + ".");
  const auto onSphere = [&](const SurfacePoint& p) {
    const Triangle& t = surface.triangles[static_cast<size_t>(p.triangle)];
    const Vec3 v = p.barycentric[0] * surfaceOnSphere[static_cast<size_t>(t[0])] +
                   p.barycentric[1] * surfaceOnSphere[static_cast<size_t>(t[1])] +
                   p.barycentric[2] * surfaceOnSphere[static_cast<size_t>(t[2])];
    return Vec3(v.normalized());
  };
  // Kabsch: the rotation g minimizing sum |g a_j - c_j|^2 over the landmarks with a guess and a c_j.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  std::vector<std::pair<Vec3, Vec3>> pairs;
  for (size_t j = 0; j < guesses.size(); ++j) {
    if (!guesses[j].present() || !consensus[j]) continue;
    const Vec3 a = onSphere(guesses[j].surface);
    pairs.emplace_back(a, *consensus[j]);
    covariance += *consensus[j] * a.transpose();
  }
  if (pairs.size() < 2) throw InvalidInputError("Proposing through the sphere needs at least two initial guesses.");
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()[1] < 1e-9 * std::max(svd.singularValues()[0], 1e-300))
    throw InvalidInputError("The initial guesses' sphere images are (anti)parallel: no rotation can be fitted.");
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1.0;
  SphereProposalResult result;
  result.rotation = svd.matrixU() * d * svd.matrixV().transpose();
  for (const auto& [a, c] : pairs) result.guessResidualRad += std::acos(std::clamp((result.rotation * a).dot(c), -1.0, 1.0));
  result.guessResidualRad /= static_cast<double>(pairs.size());

  // f^-1: the closest point of the sphere mesh f(M) (its flat triangles) to g^T c_j.
  TriangleMesh sphereMesh;
  sphereMesh.vertices = surfaceOnSphere;
  sphereMesh.triangles = surface.triangles;
  const TriangleBvh tree(sphereMesh);
  result.points.resize(guesses.size());
  int shifted = 0;
  for (size_t j = 0; j < guesses.size(); ++j) {
    if (!consensus[j]) continue;
    const TriangleHit hit = tree.closest(result.rotation.transpose() * *consensus[j]);
    result.points[j] = pointOnSurface(surface, {hit.triangle, hit.barycentric}, PointState::Proposed);
    if (guesses[j].present()) {
      result.meanShift += (result.points[j].position - guesses[j].position).norm();
      ++shifted;
    }
  }
  if (shifted > 0) result.meanShift /= shifted;
  return result;
}

}  // namespace ms::gui
