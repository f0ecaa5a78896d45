#include "tests/correspondence_bench/correspondence_population.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/common/errors.h"
#include "core/prepare/remesh_surface.h"
#include "core/prepare/simplify_surface.h"
#include "core/sample/braincase_shape.h"
#include "core/topology/self_intersections.h"

namespace ms::bench {

Vec3 GaussianBumpField::operator()(const Vec3& x) const {
  Vec3 y = x;
  const double scale = -0.5 / (width * width);
  for (std::size_t m = 0; m < centres.size(); ++m) y += std::exp(scale * (x - centres[m]).squaredNorm()) * amplitudes[m];
  return y;
}

double GaussianBumpField::lipschitzBound() const {
  double sum = 0.0;
  for (const Vec3& a : amplitudes) sum += a.norm();
  return sum / (width * std::sqrt(std::exp(1.0)));
}

Vec3 SmoothDeformation::operator()(const Vec3& x) const {
  Vec3 y = centre + linear * (x - centre);
  for (const GaussianBumpField& field : bumps) y = field(y);
  return y;
}

SmoothDeformation randomDeformation(const BoundingBox& box, const DeformationOptions& options, std::uint64_t seed) {
  if (!(options.lipschitzPerScale >= 0.0 && options.lipschitzPerScale < 1.0))
    throw InvalidInputError("The deformation's Lipschitz bound per scale must be in [0, 1) to stay a diffeomorphism.");
  SplitMix64 random(seed);
  SmoothDeformation deformation;
  deformation.centre = 0.5 * (box.min + box.max);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      deformation.linear(r, c) += random.uniform(-options.affineStrength, options.affineStrength);
  if (deformation.linear.determinant() <= 0.0)
    throw InvalidInputError("The random linear part is not orientation-preserving; lower affineStrength.");
  const double diagonal = box.diagonal();
  for (const double scale : options.scales) {
    GaussianBumpField field;
    field.width = scale * diagonal;
    double amplitudeSum = 0.0;
    for (int m = 0; m < options.bumpsPerScale; ++m) {
      Vec3 centre, amplitude;
      for (int a = 0; a < 3; ++a) centre[a] = random.uniform(box.min[a], box.max[a]);
      for (int a = 0; a < 3; ++a) amplitude[a] = random.uniform(-1.0, 1.0);
      amplitudeSum += amplitude.norm();
      field.centres.push_back(centre);
      field.amplitudes.push_back(amplitude);
    }
    // Scale so that sum_m |a_m| / (s sqrt(e)) = lipschitzPerScale.
    const double factor = amplitudeSum > 0.0 ? options.lipschitzPerScale * field.width * std::sqrt(std::exp(1.0)) / amplitudeSum : 0.0;
    for (Vec3& a : field.amplitudes) a *= factor;
    deformation.bumps.push_back(std::move(field));
  }
  return deformation;
}

SurfacePoint PopulationSpecimen::basePoint(const Vec3& pointOnSurface) const {
  const TriangleHit hit = denseTree->closest(pointOnSurface);
  SurfacePoint point;
  point.triangle = hit.triangle;
  point.barycentric = hit.barycentric;
  return point;
}

Vec3 CorrespondencePopulation::trueCorrespondent(int from, const Vec3& pointOnSurface, int to) const {
  return evaluateSurfacePoint(specimens.at(static_cast<std::size_t>(to)).dense,
                              specimens.at(static_cast<std::size_t>(from)).basePoint(pointOnSurface));
}

Vec3 CorrespondencePopulation::trueCorrespondentOnSurface(int from, const Vec3& pointOnSurface, int to) const {
  return specimens.at(static_cast<std::size_t>(to)).surfaceTree->closest(trueCorrespondent(from, pointOnSurface, to)).point;
}

std::vector<int> farthestPointVertices(const TriangleMesh& mesh, int count) {
  if (count < 1 || count > mesh.vertexCount())
    throw InvalidInputError("Farthest-point sampling of " + std::to_string(count) + " vertices out of " +
                            std::to_string(mesh.vertexCount()) + ".");
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) centroid += v;
  centroid /= mesh.vertexCount();
  std::vector<double> distance(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) distance[v] = (mesh.vertices[v] - centroid).squaredNorm();
  std::vector<int> chosen;
  for (int i = 0; i < count; ++i) {
    int best = 0;
    for (int v = 1; v < mesh.vertexCount(); ++v)
      if (distance[static_cast<std::size_t>(v)] > distance[static_cast<std::size_t>(best)]) best = v;
    chosen.push_back(best);
    // From now on: the distance to the nearest chosen vertex.
    if (i == 0) std::fill(distance.begin(), distance.end(), std::numeric_limits<double>::infinity());
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      distance[v] = std::min(distance[v], (mesh.vertices[v] - mesh.vertices[static_cast<std::size_t>(best)]).squaredNorm());
  }
  return chosen;
}

double meanEdgeLength(const TriangleMesh& mesh) {
  double sum = 0.0;
  for (const Triangle& t : mesh.triangles)
    for (int c = 0; c < 3; ++c)
      sum += (mesh.vertices[static_cast<std::size_t>(t[c])] - mesh.vertices[static_cast<std::size_t>(t[(c + 1) % 3])]).norm();
  return mesh.triangles.empty() ? 0.0 : sum / (3.0 * mesh.triangleCount());
}

namespace {

constexpr int kRemeshAttempts = 6;
constexpr double kRemeshRetryFactor = 0.85;

// The diffeomorphism keeps the continuous surface embedded; this checks the meshes themselves (a
// remesh or a simplification could still cross a narrow fold).
void requireEmbedded(const TriangleMesh& mesh, const std::string& what) {
  const SelfIntersectionResult crossings = findSelfIntersections(mesh);
  if (crossings.intersectingPairs > 0)
    throw NumericalError(what + " intersects itself (" + std::to_string(crossings.intersectingPairs) +
                         " triangle pairs); use a finer base or a smaller deformation.");
}

}  // namespace

PopulationSpecimen makeSpecimen(const std::string& id, const TriangleMesh& base,
                                const std::function<Vec3(const Vec3&)>& deformation,
                                const std::vector<int>& landmarkVertices, double targetEdgeLength) {
  PopulationSpecimen specimen;
  specimen.id = id;
  specimen.dense = base;
  for (Vec3& v : specimen.dense.vertices) v = deformation(v);
  specimen.denseTree = std::make_shared<TriangleBvh>(specimen.dense);
  requireEmbedded(specimen.dense, "The deformed base of " + id);
  specimen.surface = specimen.dense;
  if (targetEdgeLength > 0.0) {
    // A coarse remesh can cut across a narrow fold: then it is redone at a shorter edge length.
    RemeshOptions remesh;
    remesh.targetEdgeLength = targetEdgeLength;
    for (int attempt = 0;; ++attempt, remesh.targetEdgeLength *= kRemeshRetryFactor) {
      specimen.surface = remeshSurface(specimen.dense, remesh).mesh;
      if (findSelfIntersections(specimen.surface).intersectingPairs == 0) break;
      if (attempt + 1 == kRemeshAttempts) requireEmbedded(specimen.surface, "The remeshed surface of " + id);
    }
    specimen.remeshEdgeLength = remesh.targetEdgeLength;
  }
  specimen.surfaceTree = std::make_shared<TriangleBvh>(specimen.surface);
  specimen.surfaceVertexBasePoint.reserve(specimen.surface.vertices.size());
  for (const Vec3& v : specimen.surface.vertices) specimen.surfaceVertexBasePoint.push_back(specimen.basePoint(v));
  for (const int v : landmarkVertices) specimen.landmarks.push_back(specimen.dense.vertices.at(static_cast<std::size_t>(v)));
  return specimen;
}

CorrespondencePopulation makePopulation(const TriangleMesh& base, const PopulationOptions& options) {
  if (options.specimens < 2) throw InvalidInputError("A correspondence population needs at least two specimens.");
  CorrespondencePopulation population;
  if (options.baseVertices > 0 && base.vertexCount() > options.baseVertices) {
    SimplifyOptions simplify;
    simplify.targetVertices = options.baseVertices;
    population.base = simplifySurface(base, simplify).mesh;
  } else {
    population.base = base;
  }
  requireEmbedded(population.base, "The base surface");
  population.landmarkVertices = farthestPointVertices(population.base, options.landmarks);
  const BoundingBox box = boundingBox(population.base);
  const double edge = meanEdgeLength(population.base);
  SplitMix64 seeds(options.seed);
  for (int k = 0; k < options.specimens; ++k) {
    const SmoothDeformation deformation = randomDeformation(box, options.deformation, seeds.next());
    const double jitter = seeds.uniform(-options.edgeJitter, options.edgeJitter);
    char id[32];
    std::snprintf(id, sizeof id, "specimen_%02d", k + 1);
    population.specimens.push_back(makeSpecimen(id, population.base, deformation, population.landmarkVertices,
                                                options.remesh ? edge * (1.0 + jitter) : 0.0));
    population.specimens.back().deformation = deformation;
    population.sizeDiagonal += boundingBox(population.specimens.back().dense).diagonal() / options.specimens;
  }
  return population;
}

}  // namespace ms::bench
