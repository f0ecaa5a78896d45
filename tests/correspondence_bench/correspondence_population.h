#pragma once
// A population of surfaces with known point-to-point correspondence, made from one base surface
// (docs/correspondence.md "Correspondence benchmark"):
//   specimen k = a random smooth diffeomorphism phi_k of space applied to the base (same
//   triangulation: the "dense" mesh), then remeshed independently (its own vertex set and
//   triangles: the "surface" that `run` sees). Every surface vertex keeps its true base point
//   (triangle + barycentric weights of the base's connectivity), so the true correspondent of any
//   point of specimen k on specimen l is the same base point evaluated on specimen l's dense mesh.
// Landmarks are base vertices spread by farthest-point sampling; the first n of them are the
// n-landmark set (so 6 ⊂ 12 ⊂ 30 ⊂ 60).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_bvh.h"
#include "core/mesh/triangle_mesh.h"

namespace ms::bench {

// One factor of the deformation: x -> x + sum_m a_m exp(-|x - c_m|^2 / (2 s^2)). Its displacement
// has Lipschitz constant <= sum_m |a_m| / (s sqrt(e)) (the largest gradient of a Gaussian bump),
// kept < 1, so the factor is injective on all of R^3 and its Jacobian is positive definite there.
struct GaussianBumpField {
  double width = 1.0;           // s
  std::vector<Vec3> centres;    // c_m
  std::vector<Vec3> amplitudes; // a_m
  Vec3 operator()(const Vec3& x) const;
  double lipschitzBound() const;  // sum_m |a_m| / (s sqrt(e))
};

// phi = bumps[last] o ... o bumps[0] o (x -> centre + linear (x - centre)): a composition of
// diffeomorphisms of R^3, hence one (the linear part has positive determinant).
struct SmoothDeformation {
  Vec3 centre = Vec3::Zero();
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  std::vector<GaussianBumpField> bumps;
  Vec3 operator()(const Vec3& x) const;
};

struct DeformationOptions {
  // Widths of the bump fields, as fractions of the base's bounding-box diagonal: one factor per
  // scale, coarse to fine (multi-scale).
  std::vector<double> scales{0.3, 0.15, 0.075};
  int bumpsPerScale = 8;
  // Lipschitz bound of each factor's displacement (< 1: a diffeomorphism); the amplitudes are
  // drawn at random and scaled so the bound holds with equality.
  double lipschitzPerScale = 0.45;
  // Random linear part I + A with every entry of A uniform in [-affineStrength, affineStrength].
  double affineStrength = 0.08;
};

// A deterministic random deformation of the space around `box` (bump centres uniform in the box).
SmoothDeformation randomDeformation(const BoundingBox& box, const DeformationOptions& options, std::uint64_t seed);

struct PopulationSpecimen {
  std::string id;
  TriangleMesh dense;    // phi_k(base vertices), the base's triangles
  TriangleMesh surface;  // the specimen as `run` sees it (remeshed from dense, or dense itself)
  std::vector<SurfacePoint> surfaceVertexBasePoint;  // true base point of every surface vertex
  std::vector<Vec3> landmarks;  // phi_k(base landmark vertex), all of the population's landmarks
  std::shared_ptr<const TriangleBvh> denseTree;    // closest points on `dense` (the truth's lookup)
  std::shared_ptr<const TriangleBvh> surfaceTree;  // closest points on `surface`
  std::optional<SmoothDeformation> deformation;    // phi_k, when made by makePopulation
  double remeshEdgeLength = 0.0;                   // the edge length `surface` was remeshed at (0: not)

  // The true base point of a point on (or within remeshing tolerance of) this specimen's surface.
  SurfacePoint basePoint(const Vec3& pointOnSurface) const;
};

struct PopulationOptions {
  int specimens = 6;
  std::uint64_t seed = 20071;
  // The base is simplified to about this many vertices first (0: used as given).
  int baseVertices = 10000;
  DeformationOptions deformation;
  // Each specimen is remeshed (isotropic, core/prepare/remesh_surface.h) at the base's mean edge
  // length times (1 + u), u uniform in [-edgeJitter, edgeJitter], so no two specimens share a
  // triangulation. false: the surface is the dense mesh itself.
  bool remesh = true;
  double edgeJitter = 0.2;
  int landmarks = 60;  // farthest-point sampled on the base
};

struct CorrespondencePopulation {
  TriangleMesh base;
  std::vector<int> landmarkVertices;  // base vertex of every landmark, farthest-point order
  std::vector<PopulationSpecimen> specimens;
  // The population's size for relative errors: the mean over specimens of the dense mesh's
  // bounding-box diagonal (same units as the base, mm for brain.ply).
  double sizeDiagonal = 0.0;

  // The true correspondent on specimen `to` (a point of its dense mesh) of a point on specimen
  // `from`'s surface.
  Vec3 trueCorrespondent(int from, const Vec3& pointOnSurface, int to) const;
  // The same point moved onto `to`'s surface (closest point): the truth every method is measured
  // against, since both `run` and the baseline give points on the surface they were given.
  Vec3 trueCorrespondentOnSurface(int from, const Vec3& pointOnSurface, int to) const;
};

// Farthest-point sampling on the vertices (Euclidean): the first is the vertex farthest from the
// centroid (lowest index on ties), each next one the farthest from those chosen. Deterministic.
std::vector<int> farthestPointVertices(const TriangleMesh& mesh, int count);

// A specimen made from `base` by `deformation` (its dense mesh), remeshed at `targetEdgeLength`
// (<= 0: not remeshed), with the true base point of every surface vertex and the landmarks at
// deformation(base vertex). A remesh that intersects itself (it can cut across a narrow fold) is
// redone at 0.85 x the edge length, up to 6 times. NumericalError when the dense mesh or the last
// remesh intersects itself.
PopulationSpecimen makeSpecimen(const std::string& id, const TriangleMesh& base,
                                const std::function<Vec3(const Vec3&)>& deformation,
                                const std::vector<int>& landmarkVertices, double targetEdgeLength);

// The population: `base` simplified to options.baseVertices, options.specimens random deformations
// (seeded by options.seed and the specimen's index), each remeshed independently. NumericalError
// when the (simplified) base or a specimen's mesh intersects itself.
CorrespondencePopulation makePopulation(const TriangleMesh& base, const PopulationOptions& options);

double meanEdgeLength(const TriangleMesh& mesh);

}  // namespace ms::bench
