#include "core/conformal/local_conformal_polish.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <Eigen/SparseCholesky>
#include <limits>
#include <map>

#include "core/mesh/sphere_folds.h"
#include "core/mesh/vertex_stars.h"

namespace ms {
namespace {

using Point = Eigen::Vector2d;
inline double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

// One triangle of a star in the chart: v (free, at p), then q1, q2 counter-clockwise; weights
// W = cot / 4 of the surface angle opposite each edge: w0 for q1q2, w1 for (v, q2), w2 for (v, q1).
struct StarTriangle {
  Point q1, q2;
  double w0, w1, w2;
};

// E_D / A of every star triangle with v at p; infinity when one is not positively oriented.
double starEnergy(const std::vector<StarTriangle>& star, const Point& p) {
  double sum = 0.0;
  for (const StarTriangle& s : star) {
    const double area = 0.5 * cross(s.q1 - p, s.q2 - p);
    if (!(area > 0.0)) return std::numeric_limits<double>::infinity();
    const double dirichlet = s.w0 * (s.q1 - s.q2).squaredNorm() + s.w1 * (p - s.q2).squaredNorm() + s.w2 * (p - s.q1).squaredNorm();
    sum += dirichlet / area;
  }
  return sum;
}

// Smallest 2 area / (longest edge)^2 of the star's triangles with v at p (negative when folded).
double worstShape(const std::vector<StarTriangle>& star, const Point& p) {
  double worst = std::numeric_limits<double>::infinity();
  for (const StarTriangle& s : star) {
    const double longest = std::max({(s.q1 - p).squaredNorm(), (s.q2 - p).squaredNorm(), (s.q2 - s.q1).squaredNorm()});
    worst = std::min(worst, longest > 0.0 ? cross(s.q1 - p, s.q2 - p) / longest : 0.0);
  }
  return worst;
}

// Newton steps on the star energy from p (a point of the kernel); returns the new point.
Point newtonOnStar(const std::vector<StarTriangle>& star, Point p, int steps) {
  double energy = starEnergy(star, p);
  for (int step = 0; step < steps && std::isfinite(energy); ++step) {
    Point gradient = Point::Zero();
    Eigen::Matrix2d hessian = Eigen::Matrix2d::Zero();
    for (const StarTriangle& s : star) {
      const Point d = s.q2 - s.q1;
      const double area = 0.5 * cross(s.q1 - p, s.q2 - p);
      const Point areaGradient(-0.5 * d.y(), 0.5 * d.x());
      const double dirichlet = s.w0 * d.squaredNorm() + s.w1 * (p - s.q2).squaredNorm() + s.w2 * (p - s.q1).squaredNorm();
      const Point dirichletGradient = 2.0 * s.w1 * (p - s.q2) + 2.0 * s.w2 * (p - s.q1);
      const double alpha = 2.0 * (s.w1 + s.w2);
      gradient += dirichletGradient / area - dirichlet * areaGradient / (area * area);
      hessian += alpha / area * Eigen::Matrix2d::Identity() -
                 (dirichletGradient * areaGradient.transpose() + areaGradient * dirichletGradient.transpose()) / (area * area) +
                 2.0 * dirichlet / (area * area * area) * areaGradient * areaGradient.transpose();
    }
    const Eigen::LLT<Eigen::Matrix2d> llt(hessian);
    Point direction = llt.info() == Eigen::Success ? Point(-llt.solve(gradient)) : Point(-gradient);
    if (!direction.allFinite()) break;
    const double slope = direction.dot(gradient);
    if (!(slope < 0.0)) break;
    double t = 1.0;
    bool accepted = false;
    for (int halving = 0; halving < 30; ++halving, t *= 0.5) {
      const Point trial = p + t * direction;
      const double trialEnergy = starEnergy(star, trial);
      if (trialEnergy <= energy + 1e-4 * t * slope) {
        p = trial;
        energy = trialEnergy;
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
  }
  return p;
}

// The point farthest inside all half-planes left of the link edges q1 -> q2 (Chebyshev centre of
// the kernel), by enumerating the vertices of the 3-variable linear program; false when the kernel
// is empty.
bool kernelCentre(const std::vector<StarTriangle>& star, Point& centre) {
  const int m = static_cast<int>(star.size());
  std::vector<Point> normal(m);
  std::vector<double> offset(m);
  for (int i = 0; i < m; ++i) {
    const Point d = star[i].q2 - star[i].q1;
    const double length = d.norm();
    if (!(length > 0.0)) return false;
    normal[i] = Point(-d.y(), d.x()) / length;  // distance(p) = normal . p + offset
    offset[i] = cross(star[i].q1, star[i].q2) / length;
  }
  double best = 0.0;
  bool found = false;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k) {
        Eigen::Matrix3d system;
        system << normal[i].x(), normal[i].y(), -1.0, normal[j].x(), normal[j].y(), -1.0, normal[k].x(), normal[k].y(), -1.0;
        const Eigen::Vector3d solution = system.fullPivLu().solve(Eigen::Vector3d(-offset[i], -offset[j], -offset[k]));
        if (!solution.allFinite() || !(solution.z() > best)) continue;
        const Point p(solution.x(), solution.y());
        bool feasible = true;
        for (int l = 0; l < m && feasible; ++l) feasible = normal[l].dot(p) + offset[l] >= solution.z() * (1.0 - 1e-9);
        if (!feasible) continue;
        best = solution.z();
        centre = p;
        found = true;
      }
  return found;
}

class StarChart {
public:
  StarChart(const std::vector<Triangle>& triangles, const std::vector<std::array<double, 3>>& weights,
            const VertexStars& stars, std::vector<Vec3>& sphere, double minCosine)
      : triangles_(triangles), weights_(weights), stars_(stars), sphere_(sphere), minCosine_(minCosine) {}

  // The star of v in the gnomonic chart at f_v (v at the origin); false if a neighbour is too far.
  bool build(int v) {
    const Vec3& x = sphere_[v];
    e1_ = x.unitOrthogonal();
    e2_ = x.cross(e1_);
    star_.clear();
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const int t = stars_.corners[s] / 3, k = stars_.corners[s] % 3;
      const Triangle& tri = triangles_[t];
      StarTriangle st;
      if (!chart(sphere_[tri[(k + 1) % 3]], x, st.q1) || !chart(sphere_[tri[(k + 2) % 3]], x, st.q2)) return false;
      // cot / 4 = (cot / 2) / 2
      st.w0 = 0.5 * weights_[t][k];
      st.w1 = 0.5 * weights_[t][(k + 1) % 3];
      st.w2 = 0.5 * weights_[t][(k + 2) % 3];
      star_.push_back(st);
    }
    return true;
  }
  const std::vector<StarTriangle>& star() const { return star_; }
  Vec3 lift(int v, const Point& p) const { return (sphere_[v] + p.x() * e1_ + p.y() * e2_).normalized(); }

  int foldedAround(int v) const {
    int folded = 0;
    for (int s = stars_.start[v]; s < stars_.start[v + 1]; ++s) {
      const Triangle& tri = triangles_[stars_.corners[s] / 3];
      if (isFoldedOnSphere(sphere_[tri[0]], sphere_[tri[1]], sphere_[tri[2]])) ++folded;
    }
    return folded;
  }

private:
  bool chart(const Vec3& u, const Vec3& x, Point& q) const {
    const double c = u.dot(x);
    if (!(c >= minCosine_)) return false;
    q = Point(u.dot(e1_), u.dot(e2_)) / c;
    return true;
  }
  const std::vector<Triangle>& triangles_;
  const std::vector<std::array<double, 3>>& weights_;
  const VertexStars& stars_;
  std::vector<Vec3>& sphere_;
  double minCosine_;
  Vec3 e1_, e2_;
  std::vector<StarTriangle> star_;
};

// The vertices within `rings` edges of `seeds`.
std::vector<int> growRegion(const std::vector<Triangle>& triangles, const VertexStars& stars, std::vector<int> seeds,
                            int rings, std::vector<char>& inRegion) {
  std::vector<int> region;
  for (int v : seeds)
    if (!inRegion[v]) inRegion[v] = 1, region.push_back(v);
  size_t frontBegin = 0;
  for (int ring = 0; ring < rings; ++ring) {
    const size_t frontEnd = region.size();
    for (size_t i = frontBegin; i < frontEnd; ++i)
      for (int s = stars.start[region[i]]; s < stars.start[region[i] + 1]; ++s)
        for (int u : triangles[stars.corners[s] / 3])
          if (!inRegion[u]) inRegion[u] = 1, region.push_back(u);
    frontBegin = frontEnd;
  }
  return region;
}

// Re-embeds `region` (free) with its neighbours fixed: a Floater / Tutte system with positive
// weights (the surface's cotangent weights raised to a floor) in the gnomonic chart at the
// region's centre, lifted back. Kept only if no triangle touching the region is folded after.
bool reembedRegion(const std::vector<Triangle>& triangles, const std::vector<std::array<double, 3>>& weights,
                   const VertexStars& stars, const std::vector<int>& region, std::vector<char>& inRegion,
                   std::vector<Vec3>& sphere) {
  std::map<int, int> index;  // region vertex -> unknown
  for (size_t i = 0; i < region.size(); ++i) index[region[i]] = static_cast<int>(i);
  std::vector<int> touching;
  Vec3 centre = Vec3::Zero();
  for (int v : region)
    for (int s = stars.start[v]; s < stars.start[v + 1]; ++s) touching.push_back(stars.corners[s] / 3);
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
  for (int t : touching)
    for (int u : triangles[t]) centre += sphere[u];
  if (!(centre.norm() > 0.0)) return false;
  centre.normalize();
  const Vec3 e1 = centre.unitOrthogonal(), e2 = centre.cross(e1);
  const auto chart = [&](int u, Point& q) {
    const double c = sphere[u].dot(centre);
    if (!(c > 0.3)) return false;
    q = Point(sphere[u].dot(e1), sphere[u].dot(e2)) / c;
    return true;
  };
  double meanWeight = 0.0;
  for (int t : touching)
    for (int k = 0; k < 3; ++k) meanWeight += std::abs(weights[t][k]);
  meanWeight /= 3.0 * touching.size();
  const int m = static_cast<int>(region.size());
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 2);
  for (int t : touching) {
    const Triangle& tri = triangles[t];
    for (int k = 0; k < 3; ++k) {
      const int a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];  // edge opposite corner k
      const double w = std::max(weights[t][k], 0.05 * meanWeight);
      for (const auto& [i, j] : {std::pair<int, int>{a, b}, std::pair<int, int>{b, a}}) {
        const auto row = index.find(i);
        if (row == index.end()) continue;
        entries.emplace_back(row->second, row->second, w);
        const auto column = index.find(j);
        if (column != index.end()) {
          entries.emplace_back(row->second, column->second, -w);
        } else {
          Point q;
          if (!chart(j, q)) return false;
          rhs.row(row->second) += w * q.transpose();
        }
      }
    }
  }
  for (int v : region) {
    Point q;
    if (!chart(v, q)) return false;
  }
  Eigen::SparseMatrix<double> matrix(m, m);
  matrix.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(matrix);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::MatrixXd planar = solver.solve(rhs);
  if (!planar.allFinite()) return false;
  std::vector<Vec3> previous(m);
  for (int i = 0; i < m; ++i) {
    previous[i] = sphere[region[i]];
    sphere[region[i]] = (centre + planar(i, 0) * e1 + planar(i, 1) * e2).normalized();
  }
  for (int t : touching)
    if (isFoldedOnSphere(sphere[triangles[t][0]], sphere[triangles[t][1]], sphere[triangles[t][2]])) {
      for (int i = 0; i < m; ++i) sphere[region[i]] = previous[i];
      return false;
    }
  (void)inRegion;
  return true;
}

}  // namespace

LocalPolishResult polishSphericalMapLocally(const std::vector<Triangle>& triangles,
                                            const std::vector<std::array<double, 3>>& cotHalfWeights,
                                            std::vector<Vec3>& sphere, const LocalPolishOptions& options) {
  LocalPolishResult result;
  const int n = static_cast<int>(sphere.size());
  const VertexStars stars = vertexStars(triangles, n);
  StarChart chart(triangles, cotHalfWeights, stars, sphere, options.minChartCosine);
  result.initialFolds = countSphericalFolds(triangles, sphere);
  // One MIPS Newton visit of a fold-free star; true when v moved.
  const auto polishVertex = [&](int v, int steps) {
    if (!chart.build(v)) return false;
    double worst = 0.0;
    for (const StarTriangle& st : chart.star()) {
      const double area = 0.5 * cross(st.q1, st.q2);
      if (!(area > 0.0)) return false;
      worst = std::max(worst, (st.w0 * (st.q1 - st.q2).squaredNorm() + st.w1 * st.q2.squaredNorm() + st.w2 * st.q1.squaredNorm()) / area);
    }
    if (worst < options.polishThreshold) return false;
    const Point p = newtonOnStar(chart.star(), Point::Zero(), steps);
    if (p == Point::Zero()) return false;
    const Vec3 previous = sphere[v];
    sphere[v] = chart.lift(v, p);
    if (chart.foldedAround(v) == 0) return true;
    sphere[v] = previous;
    return false;
  };

  // Untangling: the vertices of folded triangles, until a sweep moves none.
  std::vector<int> candidates;
  int folds = result.initialFolds;
  for (int sweep = 0; sweep < options.untangleSweeps && folds > 0; ++sweep) {
    candidates.clear();
    for (const Triangle& tri : triangles)
      if (isFoldedOnSphere(sphere[tri[0]], sphere[tri[1]], sphere[tri[2]])) candidates.insert(candidates.end(), tri.begin(), tri.end());
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    int moved = 0;
    for (int v : candidates) {
      const int before = chart.foldedAround(v);
      if (before == 0 || !chart.build(v)) continue;
      Point centre;
      if (!kernelCentre(chart.star(), centre)) continue;
      // The MIPS optimum keeps a surface sliver's image thin; where that is thinner than the
      // widening's quality floor the kernel's centre stays (a later deformation could turn it).
      const Point polished = newtonOnStar(chart.star(), centre, 4 * options.newtonSteps);
      if (worstShape(chart.star(), polished) >= options.minShapeQuality) centre = polished;
      const Vec3 previous = sphere[v];
      sphere[v] = chart.lift(v, centre);
      if (chart.foldedAround(v) < before) ++moved;
      else sphere[v] = previous;
    }
    result.untangleMoves += moved;
    folds = countSphericalFolds(triangles, sphere);
    if (moved == 0) break;
  }

  // What a single vertex cannot untangle: re-embed growing regions around each folded triangle.
  std::vector<char> inRegion(n, 0);
  long long budget = 20LL * n + 10000;  // vertices re-embedded in all attempts: bounded work
  for (size_t t = 0; t < triangles.size() && folds > 0 && budget > 0; ++t) {
    const Triangle& tri = triangles[t];
    if (!isFoldedOnSphere(sphere[tri[0]], sphere[tri[1]], sphere[tri[2]])) continue;
    for (int rings : {1, 2, 3, 5, 8, 13, 21}) {
      const std::vector<int> region = growRegion(triangles, stars, {tri.begin(), tri.end()}, rings, inRegion);
      budget -= static_cast<long long>(region.size());
      const bool repaired = reembedRegion(triangles, cotHalfWeights, stars, region, inRegion, sphere);
      for (int v : region) inRegion[v] = 0;
      if (repaired) {
        ++result.repairedRegions;
        result.repairedVertices += static_cast<int>(region.size());
        for (int sweep = 0; sweep < options.regionSweeps; ++sweep)  // MIPS barrier descent on the region
          for (int v : region) polishVertex(v, options.newtonSteps);
        break;
      }
    }
    if (budget <= 0) break;
    folds = countSphericalFolds(triangles, sphere);
  }

  for (int sweep = 0; sweep < options.sweeps; ++sweep, ++result.sweeps) {
    int moved = 0;
    for (int v = 0; v < n; ++v)
      if (polishVertex(v, options.newtonSteps)) ++moved;
    result.polishMoves += moved;
  }
  result.finalFolds = countSphericalFolds(triangles, sphere);
  return result;
}

}  // namespace ms
