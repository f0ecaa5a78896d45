#include "core/conformal/angle_polish.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/mesh/sphere_folds.h"
#include "core/mesh/vertex_stars.h"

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

// One star triangle as seen from its vertex v: the other two corners b, c (in the triangle's
// order after v) and the surface's angles at v, b, c.
struct StarTriangle {
  Vec3 b, c;
  std::array<double, 3> target;
};

double square(double x) { return x * x; }

struct StarState {
  double energy = 0.0;  // E over the star (the sum of r^2)
  Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
  Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
  double worstShape = std::numeric_limits<double>::infinity();
  double shortestEdge = std::numeric_limits<double>::infinity();
};

// The flat triangle (x, b, c): twice its area |n| (n = (b - x) x (c - x)) gives both angles at b
// and c by atan2, and its shape quality; one cross product and one square root per triangle.
struct FlatTriangle {
  Vec3 n;
  double doubleArea, atB, atC;
  FlatTriangle(const Vec3& x, const Vec3& b, const Vec3& c)
      : n((b - x).cross(c - x)),
        doubleArea(n.norm()),
        atB(fastAngle(doubleArea, (x - b).dot(c - b))),
        atC(fastAngle(doubleArea, (b - c).dot(x - c))) {}
};

// The Gauss-Newton normal equations J^T J, J^T r in the tangent basis (e1, e2) at x, with the
// star's energy, worst shape and shortest edge, in one pass. With N the triangle's unit normal,
// moving x turns the angle at b by grad = N x (x - b) / |x - b|^2 (perpendicular to the edge, in
// the plane; 1 / |x - b| per unit length) and the angle at c by -N x (x - c) / |x - c|^2.
StarState starState(const std::vector<StarTriangle>& star, const Vec3& x, const Vec3& e1, const Vec3& e2) {
  StarState state;
  for (const StarTriangle& st : star) {
    const Vec3 &b = st.b, &c = st.c;
    const FlatTriangle flat(x, b, c);
    const double residual[3] = {kPi - flat.atB - flat.atC - st.target[0], flat.atB - st.target[1],
                                flat.atC - st.target[2]};
    const double toB2 = (x - b).squaredNorm(), toC2 = (x - c).squaredNorm();
    Vec3 gradB = Vec3::Zero(), gradC = Vec3::Zero();
    if (flat.doubleArea > 0.0) {
      const Vec3 normal = flat.n / flat.doubleArea;
      gradB = normal.cross(x - b) / toB2;
      gradC = -normal.cross(x - c) / toC2;
    }
    const Vec3 gradient[3] = {-gradB - gradC, gradB, gradC};
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector2d row(gradient[j].dot(e1), gradient[j].dot(e2));
      state.jtj += row * row.transpose();
      state.jtr += residual[j] * row;
      state.energy += residual[j] * residual[j];
    }
    const double longest = std::max({toB2, toC2, (b - c).squaredNorm()});
    state.worstShape = std::min(state.worstShape, longest > 0.0 ? flat.doubleArea / longest : 0.0);
    state.shortestEdge = std::min(state.shortestEdge, std::sqrt(toB2));
  }
  return state;
}

// E over the star with v at y, or infinity when a star triangle is folded or thinner than `floor`.
double trialEnergy(const std::vector<StarTriangle>& star, const Vec3& y, double floor) {
  double sum = 0.0;
  for (const StarTriangle& st : star) {
    if (isFoldedOnSphere(y, st.b, st.c)) return std::numeric_limits<double>::infinity();
    const FlatTriangle flat(y, st.b, st.c);
    const double longest = std::max({(st.b - y).squaredNorm(), (st.c - y).squaredNorm(), (st.b - st.c).squaredNorm()});
    if (!(longest > 0.0) || flat.doubleArea / longest < floor) return std::numeric_limits<double>::infinity();
    sum += square(kPi - flat.atB - flat.atC - st.target[0]) + square(flat.atB - st.target[1]) +
           square(flat.atC - st.target[2]);
  }
  return sum;
}

}  // namespace

std::vector<std::vector<int>> polishColourClasses(const std::vector<Triangle>& triangles, const VertexStars& stars) {
  const int vertexCount = static_cast<int>(stars.start.size()) - 1;
  std::vector<int> colour(vertexCount, -1);
  std::vector<int> usedBy;  // usedBy[c] == v: colour c is taken around v
  std::vector<std::vector<int>> classes;
  for (int v = 0; v < vertexCount; ++v) {
    for (int s = stars.start[v]; s < stars.start[v + 1]; ++s)
      for (int u : triangles[stars.triangle(s)])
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

AnglePolishResult polishCornerAngles(const std::vector<Triangle>& triangles,
                                     const std::vector<std::array<double, 3>>& surfaceAngles, std::vector<Vec3>& sphere,
                                     const AnglePolishOptions& options) {
  const VertexStars stars = vertexStars(triangles, static_cast<int>(sphere.size()));
  return polishCornerAngles(triangles, stars, polishColourClasses(triangles, stars), surfaceAngles, sphere, options);
}

AnglePolishResult polishCornerAngles(const std::vector<Triangle>& triangles, const VertexStars& stars,
                                     const std::vector<std::vector<int>>& colourClasses,
                                     const std::vector<std::array<double, 3>>& surfaceAngles, std::vector<Vec3>& sphere,
                                     const AnglePolishOptions& options) {
  AnglePolishResult result;
  const int n = static_cast<int>(sphere.size());
  if (static_cast<int>(stars.start.size()) != n + 1 || surfaceAngles.size() != triangles.size())
    throw InvalidInputError("Angle polish: the vertex stars or the surface angles are for another mesh.");
  const int threads = options.threads > 0 ? options.threads : hardwareThreadCount();
  std::vector<char> moved(n, 0);
  const auto polishVertex = [&](int v, std::vector<StarTriangle>& star) {
    star.clear();
    for (int s = stars.start[v]; s < stars.start[v + 1]; ++s) {
      const Triangle& tri = triangles[stars.triangle(s)];
      const int k = stars.corner(s);
      const std::array<double, 3>& target = surfaceAngles[stars.triangle(s)];
      star.push_back({sphere[tri[(k + 1) % 3]], sphere[tri[(k + 2) % 3]], {target[k], target[(k + 1) % 3], target[(k + 2) % 3]}});
    }
    const Vec3 x = sphere[v];
    const Vec3 e1 = x.unitOrthogonal(), e2 = x.cross(e1);
    const StarState state = starState(star, x, e1, e2);
    const Eigen::Vector2d delta =
        -(state.jtj + 1e-12 * state.jtj.trace() * Eigen::Matrix2d::Identity()).ldlt().solve(state.jtr);
    Vec3 step = delta.x() * e1 + delta.y() * e2;
    if (!step.allFinite() || !(step.norm() > 0.0)) return;
    const double cap = 0.5 * state.shortestEdge;  // no jump across the star
    if (step.norm() > cap) step *= cap / step.norm();
    const double floor = std::min(options.minShapeQuality, state.worstShape);
    for (int halving = 0; halving <= options.halvings; ++halving, step *= 0.5) {
      const Vec3 y = (x + step).normalized();
      if (trialEnergy(star, y, floor) < state.energy) {
        sphere[v] = y;  // only v's own entry: no vertex of this class shares a triangle with v
        moved[v] = 1;
        return;
      }
    }
  };
  for (int sweep = 0; sweep < options.sweeps; ++sweep)
    for (const std::vector<int>& members : colourClasses)
      parallelForChunks(
          static_cast<std::int64_t>(members.size()), threads,
          [&](std::int64_t begin, std::int64_t end, std::int64_t) {
            std::vector<StarTriangle> star;
            for (std::int64_t i = begin; i < end; ++i) polishVertex(members[i], star);
          },
          kVerticesPerChunk);
  for (int v = 0; v < n; ++v) result.movedVertices += moved[v];
  return result;
}

}  // namespace ms
