#include "core/conformal/angle_polish.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/common/parallel_for.h"
#include "core/conformal/fold_untangling.h"
#include "core/mesh/sphere_folds.h"

namespace ms {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A colour class holds an eighth of the vertices or so: small chunks keep both cores busy on it.
constexpr std::int64_t kVerticesPerChunk = 256;

// atan2(y, x) for y >= 0 (an angle in [0, pi]) to within 2e-10 rad, in a third of libm's time
// (which was most of this step's): the octant reduces to t in [0, 1], then
// atan t = pi/6 + atan((sqrt 3 t - 1) / (sqrt 3 + t)) to t in [0, tan(pi/12)], where the Taylor
// series to t^13 leaves at most t^15 / 15 = 1.7e-10. Literal coefficients: with -frounding-math
// the compiler does not fold 1.0 / 13.0.
double fastAngle(double y, double x) {
  constexpr double kSqrt3 = 1.7320508075688772, kTanPiOver12 = 0.2679491924311227;
  const double ax = std::abs(x);
  const double low = std::min(y, ax), high = std::max(y, ax);
  if (!(high > 0.0)) return 0.0;
  // Selects rather than branches: which side each test falls is data, and mispredicted.
  const double ratio = low / high;
  const bool reduce = ratio > kTanPiOver12;
  const double t = reduce ? (kSqrt3 * ratio - 1.0) / (kSqrt3 + ratio) : ratio;
  const double t2 = t * t;
  const double series =
      1.0 + t2 * (-0.3333333333333333 +
                  t2 * (0.2 + t2 * (-0.14285714285714285 +
                                    t2 * (0.1111111111111111 + t2 * (-0.09090909090909091 + t2 * 0.07692307692307693)))));
  double angle = (reduce ? kPi / 6.0 : 0.0) + t * series;
  angle = y > ax ? kPi / 2.0 - angle : angle;
  return x < 0.0 ? kPi - angle : angle;
}

double angleBetween(const Vec3& u, const Vec3& w) { return fastAngle(u.cross(w).norm(), u.dot(w)); }

// Triangles around each vertex, with the vertex's corner in each (CSR, triangle order).
struct Stars {
  std::vector<int> start;
  std::vector<int> corner;  // 3 * triangle + corner
};

Stars vertexStars(const std::vector<Triangle>& triangles, int vertexCount) {
  Stars stars;
  stars.start.assign(vertexCount + 1, 0);
  for (const Triangle& tri : triangles)
    for (int v : tri) ++stars.start[v + 1];
  for (int v = 0; v < vertexCount; ++v) stars.start[v + 1] += stars.start[v];
  stars.corner.resize(stars.start[vertexCount]);
  std::vector<int> fill(stars.start.begin(), stars.start.end() - 1);
  for (size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) stars.corner[fill[triangles[t][k]]++] = static_cast<int>(3 * t + k);
  return stars;
}

// Greedy colouring in vertex order: the smallest colour no vertex of a shared triangle has.
// Returns the vertices grouped by colour, each group in vertex order.
std::vector<std::vector<int>> colourClasses(const std::vector<Triangle>& triangles, const Stars& stars, int vertexCount) {
  std::vector<int> colour(vertexCount, -1);
  std::vector<int> usedBy;  // usedBy[c] == v: colour c is taken around v
  std::vector<std::vector<int>> classes;
  for (int v = 0; v < vertexCount; ++v) {
    for (int s = stars.start[v]; s < stars.start[v + 1]; ++s)
      for (int u : triangles[stars.corner[s] / 3])
        if (u != v && colour[u] >= 0) {
          if (colour[u] >= static_cast<int>(usedBy.size())) usedBy.resize(colour[u] + 1, -1);
          usedBy[colour[u]] = v;
        }
    int c = 0;
    while (c < static_cast<int>(usedBy.size()) && usedBy[c] == v) ++c;
    colour[v] = c;
    if (c >= static_cast<int>(classes.size())) classes.resize(c + 1);
    classes[c].push_back(v);
  }
  return classes;
}

class StarAngles {
public:
  StarAngles(const std::vector<Triangle>& triangles, const std::vector<std::array<double, 3>>& surfaceAngles,
             const Stars& stars, const std::vector<Vec3>& sphere)
      : triangles_(triangles), surfaceAngles_(surfaceAngles), stars_(stars), sphere_(sphere) {}

  // E over v's star with v at x.
  double energy(int v, const Vec3& x) const {
    double sum = 0.0;
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const int t = stars_.corner[s] / 3, k = stars_.corner[s] % 3;
      const Vec3& b = sphere_[triangles_[t][(k + 1) % 3]];
      const Vec3& c = sphere_[triangles_[t][(k + 2) % 3]];
      const double atB = angleBetween(x - b, c - b), atC = angleBetween(b - c, x - c);
      const double atV = kPi - atB - atC;
      const std::array<double, 3>& target = surfaceAngles_[t];
      sum += square(atV - target[k]) + square(atB - target[(k + 1) % 3]) + square(atC - target[(k + 2) % 3]);
    }
    return sum;
  }

  // Gauss-Newton normal equations in the tangent basis (e1, e2) at x: J^T J and J^T r. Returns E
  // over the star (the sum of r^2).
  double normalEquations(int v, const Vec3& x, const Vec3& e1, const Vec3& e2, Eigen::Matrix2d& jtj,
                         Eigen::Vector2d& jtr) const {
    jtj.setZero();
    jtr.setZero();
    double sum = 0.0;
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const int t = stars_.corner[s] / 3, k = stars_.corner[s] % 3;
      const Vec3& b = sphere_[triangles_[t][(k + 1) % 3]];
      const Vec3& c = sphere_[triangles_[t][(k + 2) % 3]];
      const double atB = angleBetween(x - b, c - b), atC = angleBetween(b - c, x - c);
      const std::array<double, 3>& target = surfaceAngles_[t];
      const double residual[3] = {kPi - atB - atC - target[k], atB - target[(k + 1) % 3], atC - target[(k + 2) % 3]};
      // Moving x towards the far side of edge (b, x) turns the angle at b down by 1 / |x - b|.
      const Vec3 gradB = -awayFrom(x - b, c - b) / (x - b).norm();
      const Vec3 gradC = -awayFrom(x - c, b - c) / (x - c).norm();
      const Vec3 gradient[3] = {-gradB - gradC, gradB, gradC};
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector2d row(gradient[j].dot(e1), gradient[j].dot(e2));
        jtj += row * row.transpose();
        jtr += residual[j] * row;
        sum += residual[j] * residual[j];
      }
    }
    return sum;
  }

  bool acceptable(int v, const Vec3& x, double floor) const {
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const int t = stars_.corner[s] / 3, k = stars_.corner[s] % 3;
      const Vec3& b = sphere_[triangles_[t][(k + 1) % 3]];
      const Vec3& c = sphere_[triangles_[t][(k + 2) % 3]];
      if (isFoldedOnSphere(x, b, c) || chordalShapeQuality(x, b, c) < floor) return false;
    }
    return true;
  }

  double worstShape(int v, const Vec3& x) const {
    double worst = std::numeric_limits<double>::infinity();
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const int t = stars_.corner[s] / 3, k = stars_.corner[s] % 3;
      worst = std::min(worst, chordalShapeQuality(x, sphere_[triangles_[t][(k + 1) % 3]], sphere_[triangles_[t][(k + 2) % 3]]));
    }
    return worst;
  }

  double shortestEdge(int v, const Vec3& x) const {
    double shortest = std::numeric_limits<double>::infinity();
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const int t = stars_.corner[s] / 3, k = stars_.corner[s] % 3;
      shortest = std::min(shortest, (sphere_[triangles_[t][(k + 1) % 3]] - x).norm());
    }
    return shortest;
  }

private:
  static double square(double x) { return x * x; }
  // The unit component of `towards` perpendicular to `edge`.
  static Vec3 awayFrom(const Vec3& edge, const Vec3& towards) {
    const Vec3 perpendicular = towards - (towards.dot(edge) / edge.squaredNorm()) * edge;
    const double length = perpendicular.norm();
    return length > 0.0 ? Vec3(perpendicular / length) : Vec3::Zero();
  }

  const std::vector<Triangle>& triangles_;
  const std::vector<std::array<double, 3>>& surfaceAngles_;
  const Stars& stars_;
  const std::vector<Vec3>& sphere_;
};

}  // namespace

AnglePolishResult polishCornerAngles(const std::vector<Triangle>& triangles,
                                     const std::vector<std::array<double, 3>>& surfaceAngles, std::vector<Vec3>& sphere,
                                     const AnglePolishOptions& options) {
  AnglePolishResult result;
  const int n = static_cast<int>(sphere.size());
  const int threads = options.threads > 0 ? options.threads : hardwareThreadCount();
  const Stars stars = vertexStars(triangles, n);
  const StarAngles angles(triangles, surfaceAngles, stars, sphere);
  const std::vector<std::vector<int>> classes = colourClasses(triangles, stars, n);
  std::vector<char> moved(n, 0);
  for (int sweep = 0; sweep < options.sweeps; ++sweep)
    for (const std::vector<int>& members : classes)
      parallelFor(static_cast<std::int64_t>(members.size()), threads, [&](std::int64_t i) {
        const int v = members[i];
        const Vec3 x = sphere[v];
        const Vec3 e1 = x.unitOrthogonal(), e2 = x.cross(e1);
        Eigen::Matrix2d jtj;
        Eigen::Vector2d jtr;
        const double before = angles.normalEquations(v, x, e1, e2, jtj, jtr);
        const Eigen::Vector2d delta = -(jtj + 1e-12 * jtj.trace() * Eigen::Matrix2d::Identity()).ldlt().solve(jtr);
        Vec3 step = delta.x() * e1 + delta.y() * e2;
        if (!step.allFinite() || !(step.norm() > 0.0)) return;
        const double cap = 0.5 * angles.shortestEdge(v, x);  // no jump across the star
        if (step.norm() > cap) step *= cap / step.norm();
        const double floor = std::min(options.minShapeQuality, angles.worstShape(v, x));
        for (int halving = 0; halving <= options.halvings; ++halving, step *= 0.5) {
          const Vec3 y = (x + step).normalized();
          if (angles.acceptable(v, y, floor) && angles.energy(v, y) < before) {
            sphere[v] = y;  // only v's own entry: no vertex of this class shares a triangle with v
            moved[v] = 1;
            break;
          }
        }
      }, kVerticesPerChunk);
  for (int v = 0; v < n; ++v) result.movedVertices += moved[v];
  return result;
}

}  // namespace ms
