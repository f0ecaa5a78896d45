#include "core/correspondence/groupwise_refinement.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/correspondence/landmark_hamiltonian.h"
#include "core/correspondence/sphere_geometry.h"
#include "core/mesh/icosphere.h"

namespace ms {
namespace {

using landmark_hamiltonian::projectTangent;

// The rotation Q minimizing sum |Q x - y|^2 for H = sum x y^T (Kabsch, determinant +1).
Eigen::Matrix3d kabsch(const Eigen::Matrix3d& h) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d u = svd.matrixU(), v = svd.matrixV();
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return v * d * u.transpose();
}

Vec3 centroid(const std::vector<Vec3>& x) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : x) c += p;
  return c / static_cast<double>(std::max<size_t>(1, x.size()));
}

struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double scale = 1.0;
  Vec3 centre = Vec3::Zero();
  double distance = 0.0;  // RMS after the fit
};

// The similarity of `x` onto `target` (centred already): ordinary Procrustes with scaling.
Similarity fitSimilarity(const std::vector<Vec3>& x, const std::vector<Vec3>& target) {
  Similarity s;
  s.centre = centroid(x);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  double xx = 0.0;
  for (size_t q = 0; q < x.size(); ++q) {
    const Vec3 d = x[q] - s.centre;
    h += d * target[q].transpose();
    xx += d.squaredNorm();
  }
  s.rotation = kabsch(h);
  double cross = 0.0;
  for (size_t q = 0; q < x.size(); ++q) cross += target[q].dot(s.rotation * (x[q] - s.centre));
  s.scale = xx > 0.0 ? cross / xx : 1.0;
  double sum = 0.0;
  for (size_t q = 0; q < x.size(); ++q) sum += (s.scale * (s.rotation * (x[q] - s.centre)) - target[q]).squaredNorm();
  s.distance = std::sqrt(sum / std::max<size_t>(1, x.size()));
  return s;
}

double rmsRadius(const std::vector<Vec3>& x) {
  const Vec3 c = centroid(x);
  double sum = 0.0;
  for (const Vec3& p : x) sum += (p - c).squaredNorm();
  return std::sqrt(sum / std::max<size_t>(1, x.size()));
}

double meanEdgeLength(const TriangleMesh& mesh) {
  double sum = 0.0;
  for (const Triangle& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) sum += (mesh.vertices[t[e]] - mesh.vertices[t[(e + 1) % 3]]).norm();
  return sum / (3.0 * std::max<size_t>(1, mesh.triangles.size()));
}

}  // namespace

RefinementMean refinementMean(const std::vector<const std::vector<Vec3>*>& remeshes, int procrustesIterations) {
  if (remeshes.size() < 2) throw InvalidInputError("Group-wise refinement needs at least two remeshes.");
  const size_t n = remeshes.front()->size();
  for (const auto* r : remeshes)
    if (r->size() != n) throw InvalidInputError("Group-wise refinement: the remeshes have different vertex counts.");
  double size = 0.0;
  for (const auto* r : remeshes) size += rmsRadius(*r);
  size /= remeshes.size();
  RefinementMean result;
  const Vec3 c0 = centroid(*remeshes.front());
  result.mean.resize(n);
  const double s0 = size / std::max(rmsRadius(*remeshes.front()), 1e-300);
  for (size_t q = 0; q < n; ++q) result.mean[q] = s0 * ((*remeshes.front())[q] - c0);
  std::vector<Similarity> fits(remeshes.size());
  for (int iteration = 0; iteration < std::max(1, procrustesIterations); ++iteration) {
    for (size_t i = 0; i < remeshes.size(); ++i) fits[i] = fitSimilarity(*remeshes[i], result.mean);
    std::vector<Vec3> mean(n, Vec3::Zero());
    for (size_t i = 0; i < remeshes.size(); ++i)
      for (size_t q = 0; q < n; ++q) mean[q] += fits[i].scale * (fits[i].rotation * ((*remeshes[i])[q] - fits[i].centre));
    for (Vec3& p : mean) p /= static_cast<double>(remeshes.size());
    const Vec3 c = centroid(mean);
    const double s = size / std::max(rmsRadius(mean), 1e-300);
    for (size_t q = 0; q < n; ++q) result.mean[q] = s * (mean[q] - c);
  }
  for (const auto* r : remeshes) {
    const Similarity fit = fitSimilarity(*r, result.mean);
    result.rotations.push_back(fit.rotation);
    result.scales.push_back(fit.scale);
    result.centres.push_back(fit.centre);
    result.distances.push_back(fit.distance);
  }
  return result;
}

double distanceToMean(const std::vector<Vec3>& remesh, const std::vector<Vec3>& mean) {
  return fitSimilarity(remesh, mean).distance;
}

Vec3 SlidingField::at(const Vec3& y) const {
  double m = 1.0;
  for (const Vec3& c : fixedPoints) m *= 1.0 - mask.value((y - c).squaredNorm());
  if (m == 0.0) return Vec3::Zero();
  Vec3 sum = Vec3::Zero();
  for (size_t k = 0; k < centres.size(); ++k) {
    const double phi = kernel.value((y - centres[k]).squaredNorm());
    if (phi != 0.0) sum += phi * coefficients[k];
  }
  return m * projectTangent(y, sum);
}

SlidingField makeSlidingField(const std::vector<Vec3>& fixedPoints, const GroupwiseRefinementOptions& options) {
  const TriangleMesh centres = makeIcosphere(options.basisLevel);
  const double spacing = meanEdgeLength(centres);
  SlidingField field;
  field.kernel = WendlandKernel{options.basisWidthFactor * spacing};
  field.mask = WendlandKernel{options.landmarkMaskFactor * spacing};
  field.centres = centres.vertices;
  field.coefficients.assign(centres.vertices.size(), Vec3::Zero());
  field.fixedPoints = fixedPoints;
  return field;
}

void flowSlidingField(const SlidingField& field, double scale, int steps, std::vector<Vec3>& points) {
  const double h = 1.0 / std::max(1, steps);
  for (Vec3& y : points)
    for (int step = 0; step < steps; ++step) {
      const Vec3 k1 = scale * field.at(y);
      const Vec3 k2 = scale * field.at(y + (h / 2.0) * k1);
      const Vec3 k3 = scale * field.at(y + (h / 2.0) * k2);
      const Vec3 k4 = scale * field.at(y + h * k3);
      y = landmark_hamiltonian::rk4Step(y, h, k1, k2, k3, k4);
    }
}

double BendingEnergy::operator()(const std::vector<Vec3>& fixed, const std::vector<Vec3>& sliding) const {
  const int n = static_cast<int>(form.rows());
  Eigen::MatrixX3d y(n, 3);
  for (int i = 0; i < fixedCount; ++i) y.row(i) = fixed[i].transpose();
  for (int a = fixedCount; a < n; ++a) y.row(a) = sliding[a - fixedCount].transpose();
  return (y.transpose() * (form * y)).trace();
}

BendingEnergy bendingEnergyAgainst(const std::vector<Vec3>& fixedReference, const std::vector<Vec3>& slidingReference,
                                   double smoothing, int threads, const Progress& progress) {
  std::vector<Vec3> points = fixedReference;
  points.insert(points.end(), slidingReference.begin(), slidingReference.end());
  const int n = static_cast<int>(points.size());
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 4, n + 4);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) system(i, j) = -(points[i] - points[j]).norm();
    if (i >= static_cast<int>(fixedReference.size())) system(i, i) += smoothing;
    system(i, n) = system(n, i) = 1.0;
    for (int d = 0; d < 3; ++d) system(i, n + 1 + d) = system(n + 1 + d, i) = points[i][d];
  }
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
  BendingEnergy energy;
  energy.fixedCount = static_cast<int>(fixedReference.size());
  energy.form.resize(n, n);
  // Columns of L^-1 in blocks of a fixed size, so the bits do not depend on the thread count.
  constexpr std::int64_t kColumns = 256;
  parallelForChunks(
      n, threads > 0 ? threads : hardwareThreadCount(),
      [&](std::int64_t begin, std::int64_t end, std::int64_t) {
        progress.throwIfCancelled();  // a form of 2,600 points takes seconds
        Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n + 4, end - begin);
        for (std::int64_t c = begin; c < end; ++c) unit(c, c - begin) = 1.0;
        energy.form.middleCols(begin, end - begin) = lu.solve(unit).topRows(n);
      },
      kColumns);
  energy.form = 0.5 * (energy.form + energy.form.transpose()).eval();
  return energy;
}

std::vector<size_t> commonLandmarks(const std::vector<const std::vector<std::optional<Vec3>>*>& landmarks) {
  std::vector<size_t> common;
  if (landmarks.empty()) return common;
  for (size_t j = 0; j < landmarks.front()->size(); ++j)
    if (std::all_of(landmarks.begin(), landmarks.end(),
                    [&](const auto* l) { return j < l->size() && (*l)[j].has_value(); }))
      common.push_back(j);
  return common;
}

BendingEnergy bendingEnergyAgainstMean(const RefinementMean& mean,
                                       const std::vector<const std::vector<std::optional<Vec3>>*>& landmarks,
                                       const std::vector<size_t>& common, int count, double smoothingFactor,
                                       int threads, const Progress& progress) {
  if (count > static_cast<int>(mean.mean.size()))
    throw InvalidInputError("Group-wise refinement: more semilandmarks asked for than the remeshes have.");
  std::vector<Vec3> fixed;
  for (size_t j : common) {
    Vec3 sum = Vec3::Zero();
    for (size_t i = 0; i < landmarks.size(); ++i)
      sum += mean.scales[i] * (mean.rotations[i] * (*(*landmarks[i])[j] - mean.centres[i]));
    fixed.push_back(sum / static_cast<double>(landmarks.size()));
  }
  const std::vector<Vec3> sliding(mean.mean.begin(), mean.mean.begin() + count);
  return bendingEnergyAgainst(fixed, sliding, smoothingFactor * rmsRadius(sliding), threads, progress);
}

RefinementStep refineSpecimenStep(const TriangleMesh& surface, const std::vector<Vec3>& sphere,
                                  const std::vector<Vec3>& remesh, const std::vector<Vec3>& landmarks,
                                  const BendingEnergy& energy, const TriangleMesh& samplingSphere,
                                  const SlidingField& basis, const GroupwiseRefinementOptions& options,
                                  const Progress& progress) {
  const int n = static_cast<int>(energy.form.rows()), fixed = energy.fixedCount, count = n - fixed;
  if (count > samplingSphere.vertexCount() || landmarks.size() != static_cast<size_t>(fixed))
    throw InvalidInputError("Group-wise refinement: the bending energy does not match the sampling sphere or the landmarks.");
  RefinementStep result;
  result.sphere = sphere;
  result.field = basis;
  result.energyBefore = result.energyAfter = energy(landmarks, remesh);

  // The semilandmarks move by J_q v(q), J_q the surface's differential on the sampling sphere: the
  // linear map from the field's coefficients to their moves, one sparse matrix per coordinate.
  std::vector<std::vector<int>> ring(count);
  for (const Triangle& t : samplingSphere.triangles)
    for (int e = 0; e < 3; ++e)
      if (t[e] < count) {
        ring[t[e]].push_back(t[(e + 1) % 3]);
        ring[t[e]].push_back(t[(e + 2) % 3]);
      }
  const int k = static_cast<int>(basis.centres.size());
  std::vector<Vec3> e1(k), e2(k);
  for (int c = 0; c < k; ++c) sphere::tangentBasis(basis.centres[c], e1[c], e2[c]);
  std::vector<Eigen::Triplet<double>> entries[3];
  for (int q = 0; q < count; ++q) {
    if (q % 512 == 0) progress.step(0.2 * q / count, "refinement fit");
    const Vec3& y = samplingSphere.vertices[q];
    double m = 1.0;
    for (const Vec3& c : basis.fixedPoints) m *= 1.0 - basis.mask.value((y - c).squaredNorm());
    if (m == 0.0) continue;
    Vec3 f1, f2;
    sphere::tangentBasis(y, f1, f2);
    // The differential (3 x 2 in the tangent basis), least squares over the ring.
    Eigen::Matrix2d uu = Eigen::Matrix2d::Zero();
    Eigen::Matrix<double, 3, 2> ru = Eigen::Matrix<double, 3, 2>::Zero();
    for (int nb : ring[q]) {
      const Vec3 d = samplingSphere.vertices[nb] - y;
      const Eigen::Vector2d u(f1.dot(d), f2.dot(d));
      uu += u * u.transpose();
      ru += (remesh[nb] - remesh[q]) * u.transpose();
    }
    if (!(std::abs(uu.determinant()) > 0.0)) continue;
    const Eigen::Matrix<double, 3, 2> jacobian = ru * uu.inverse();
    for (int c = 0; c < k; ++c) {
      const double phi = basis.kernel.value((y - basis.centres[c]).squaredNorm());
      if (phi == 0.0) continue;
      Eigen::Matrix2d fe;
      fe << f1.dot(e1[c]), f1.dot(e2[c]), f2.dot(e1[c]), f2.dot(e2[c]);
      const Eigen::Matrix<double, 3, 2> block = (m * phi) * jacobian * fe;
      for (int d = 0; d < 3; ++d)
        for (int j = 0; j < 2; ++j) entries[d].emplace_back(fixed + q, 2 * c + j, block(d, j));
    }
  }
  // Minimize E(Y0 + A b) + ridge |b|^2: (A^T B A + ridge) b = -A^T B Y0, per coordinate summed.
  Eigen::MatrixX3d y0(n, 3);
  for (int i = 0; i < fixed; ++i) y0.row(i) = landmarks[i].transpose();
  for (int a = 0; a < count; ++a) y0.row(fixed + a) = remesh[a].transpose();
  const Eigen::MatrixX3d by0 = energy.form * y0;
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * k);
  for (int d = 0; d < 3; ++d) {
    Eigen::SparseMatrix<double> a(n, 2 * k);
    a.setFromTriplets(entries[d].begin(), entries[d].end());
    const Eigen::MatrixXd ba = energy.form * a;
    normal += a.transpose() * ba;
    rhs -= a.transpose() * by0.col(d);
  }
  progress.step(0.4, "refinement solve");
  normal = 0.5 * (normal + normal.transpose()).eval();
  const double meanDiagonal = normal.diagonal().sum() / static_cast<double>(2 * k);
  if (!(meanDiagonal > 0.0)) return result;
  normal.diagonal().array() += options.ridge * meanDiagonal;
  const Eigen::VectorXd u = normal.llt().solve(rhs);
  if (!u.allFinite()) return result;
  for (int c = 0; c < k; ++c) result.field.coefficients[c] = u[2 * c] * e1[c] + u[2 * c + 1] * e2[c];

  double largest = 0.0;
  for (int q = 0; q < count; ++q) largest = std::max(largest, result.field.at(samplingSphere.vertices[q]).norm());
  if (!(largest > 0.0)) return result;
  const double spacing = basis.kernel.width / options.basisWidthFactor;
  double stepScale = std::min(1.0, options.maxStepFactor * spacing / largest);
  for (int halving = 0; halving <= options.maxHalvings; ++halving, stepScale *= 0.5) {
    progress.step(0.5 + 0.5 * halving / (options.maxHalvings + 1.0), "refinement step");
    result.halvings = halving;
    result.flowSteps = std::max(4, static_cast<int>(std::ceil(8.0 * stepScale * largest / spacing)));
    std::vector<Vec3> moved = sphere;
    flowSlidingField(result.field, -stepScale, result.flowSteps, moved);
    const SphereFoldReport folds = measureSphereFolds(surface.triangles, sphere, moved);
    if (folds.foldedTriangles > 0) continue;
    SphereResamplingResult resampled;
    try {
      resampled = resampleOnSphere(surface, moved, samplingSphere);
    } catch (const NumericalError&) {
      continue;
    }
    const double after = energy(landmarks, resampled.remesh.vertices);
    if (!(after < result.energyBefore)) continue;
    for (Vec3& b : result.field.coefficients) b *= stepScale;
    result.accepted = true;
    result.sphere = std::move(moved);
    result.resampled = std::move(resampled);
    result.energyAfter = after;
    result.folds = folds;
    break;
  }
  progress.step(1.0, "refinement step");
  return result;
}

}  // namespace ms
