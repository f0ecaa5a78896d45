#include "core/analysis/thin_plate_spline.h"

#include <algorithm>
#include <string>

#include <Eigen/LU>

#include "core/common/errors.h"

namespace ms {
namespace {

std::string landmarkLabel(const std::vector<std::string>& names, std::size_t i) {
  if (i < names.size() && !names[i].empty()) return "landmark '" + names[i] + "'";
  return "landmark " + std::to_string(i + 1);
}

double diagonal(const std::vector<Vec3>& points) {
  Vec3 lo = points.front();
  Vec3 hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

}  // namespace

Vec3 ThinPlateSpline::operator()(const Vec3& x) const {
  Vec3 y = affine.row(0).transpose() + affine.bottomRows<3>().transpose() * x;
  for (std::size_t i = 0; i < sourceLandmarks.size(); ++i) {
    y += (x - sourceLandmarks[i]).norm() * weights.row(static_cast<Eigen::Index>(i)).transpose();
  }
  return y;
}

ThinPlateSpline fitThinPlateSpline(const std::vector<Vec3>& source, const std::vector<Vec3>& target,
                                   const std::vector<std::string>& names, const ThinPlateSplineOptions& options) {
  if (source.size() != target.size()) {
    throw InvalidInputError("Thin-plate spline: " + std::to_string(source.size()) + " source and " +
                            std::to_string(target.size()) + " target landmarks; they must correspond.");
  }
  if (source.size() < 4) {
    throw InvalidInputError("A 3D thin-plate spline needs at least 4 landmarks that are not coplanar; got " +
                            std::to_string(source.size()) + ".");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(source.size());
  const double scale = diagonal(source);
  for (std::size_t i = 0; i < source.size(); ++i) {
    for (std::size_t j = i + 1; j < source.size(); ++j) {
      if ((source[i] - source[j]).norm() <= options.coincidenceTolerance * scale) {
        throw InvalidInputError("Thin-plate spline: " + landmarkLabel(names, i) + " and " + landmarkLabel(names, j) +
                                " coincide in the source configuration; remove one of them.");
      }
    }
  }

  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 4, n + 4);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 4, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) system(i, j) = (source[i] - source[j]).norm();
    system(i, n) = 1.0;
    system.block<1, 3>(i, n + 1) = source[i].transpose();
    rhs.row(i) = target[i].transpose();
  }
  system.bottomLeftCorner(4, n) = system.topRightCorner(n, 4).transpose();

  // Coplanar landmarks leave the affine part undetermined: P has rank < 4.
  Eigen::MatrixXd polynomial = system.topRightCorner(n, 4);
  polynomial.rightCols<3>().rowwise() -= polynomial.rightCols<3>().colwise().mean();
  polynomial.rightCols<3>() /= scale;
  Eigen::FullPivLU<Eigen::MatrixXd> polynomialLu(polynomial);
  polynomialLu.setThreshold(1e-9);
  if (polynomialLu.rank() < 4) {
    throw InvalidInputError("Thin-plate spline: the " + std::to_string(n) +
                            " source landmarks are (nearly) coplanar or collinear, so the affine part of a 3D "
                            "spline is undetermined; landmarks must span three dimensions.");
  }

  const Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
  if (!lu.isInvertible()) throw NumericalError("Thin-plate spline: the bordered system is singular.");
  const Eigen::MatrixXd solution = lu.solve(rhs);

  ThinPlateSpline spline;
  spline.sourceLandmarks = source;
  spline.weights = solution.topRows(n);
  spline.affine = solution.bottomRows<4>();
  spline.bendingEnergy = -(spline.weights.transpose() * system.topLeftCorner(n, n) * spline.weights).trace();
  for (std::size_t i = 0; i < source.size(); ++i) {
    spline.maxLandmarkError = std::max(spline.maxLandmarkError, (spline(source[i]) - target[i]).norm());
  }
  const double targetScale = std::max(diagonal(target), scale);
  if (spline.maxLandmarkError > options.interpolationTolerance * targetScale) {
    throw NumericalError("Thin-plate spline: the solved spline misses a landmark by " +
                         std::to_string(spline.maxLandmarkError) + " (ill-conditioned landmark configuration).");
  }
  return spline;
}

std::vector<Vec3> warpPoints(const ThinPlateSpline& spline, const std::vector<Vec3>& points, const Progress& progress) {
  std::vector<Vec3> out(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k % 16384 == 0) progress.step(static_cast<double>(k) / static_cast<double>(points.size()), "Thin-plate spline");
    out[k] = spline(points[k]);
  }
  return out;
}

}  // namespace ms
