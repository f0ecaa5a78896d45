#pragma once
// Step 7 of the pipeline: the shape analysis of consistently remeshed specimens (Specht, Lebrun &
// Zollikofer 2007, sec. 2.4-2.6). In order:
//   1. unit-volume scaling          p ← p / ∛V(M)                          (unit_volume.h)
//   2. rigid generalized Procrustes rotation + translation, det R = +1     (procrustes.h)
//   3. PCA through the n × n Gram matrix, PC shapes at ± k SD              (pca.h)
//   4. group means and grand mean, mean landmarks                          (group_means.h)
//   5. comparison "from" → "to" of two group means: vertex displacement (normal/tangential), log
//      area ratio (surface_comparison.h); linear morph (morph.h); landmark-only TPS warp of the
//      from-mean (thin_plate_spline.h) and its closest-point distance to the to-mean (surface_distance.h).
// See docs/analysis.md for equations, sign conventions and output files.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/pca.h"
#include "core/analysis/procrustes.h"
#include "core/analysis/surface_comparison.h"
#include "core/analysis/surface_distance.h"
#include "core/analysis/thin_plate_spline.h"
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ComparePair {
  std::string from;
  std::string to;
};

// The remeshes of a study too large to hold twice, read one specimen at a time: the analysis asks
// for each specimen's positions once (from up to `threads` threads at once) and keeps only its
// unit-volume copy, so 500 level-7 specimens need one 2 GB copy instead of two.
struct StreamedRemeshes {
  std::vector<Triangle> triangles;  // the shared connectivity (closed, outward)
  int vertexCount = 0;
  // Specimen i's positions (vertexCount of them); may throw, e.g. a file error that names the file.
  std::function<std::vector<Vec3>(std::size_t specimen)> positions;
};

struct ShapeAnalysisInput {
  // Consistent remeshes (closed, outward, one connectivity). remeshes[0].triangles is the shared
  // triangle list; every other remesh's triangles must equal it or be empty (saves memory).
  // Empty when `streamed` is set.
  std::vector<TriangleMesh> remeshes;
  std::optional<StreamedRemeshes> streamed;  // instead of remeshes
  std::vector<std::string> ids;     // one per specimen, used in CSV rows and the report
  std::vector<std::string> groups;  // one per specimen; "" = no group (still in the grand mean and PCA)
  std::vector<std::string> landmarkNames;  // template order
  // landmarks[i][l]: landmark l of specimen i in the remesh's coordinates; nullopt = missing.
  // Either empty (no landmarks) or one list of landmarkNames.size() entries per specimen.
  std::vector<std::vector<std::optional<Vec3>>> landmarks;
  // Groups to compare; default (nullopt): the first two groups in the order the specimens list them.
  std::optional<ComparePair> compare;

  std::size_t specimenCount() const { return ids.size(); }
  const std::vector<Triangle>& sharedTriangles() const;
  int sharedVertexCount() const;
};

// Streams the remesh files (PLY, as remesh/<id>.ply of a results folder), in this order. Each must
// have the first file's vertex count and triangles, else InvalidInputError names the file; the
// first file is read once here for the connectivity.
StreamedRemeshes streamRemeshFiles(std::vector<std::filesystem::path> files);

struct ShapeAnalysisOptions {
  double pcShapeStandardDeviations = 2.0;  // k: PC shapes are mean ± k·√λ·v
  int pcShapeCount = 3;                    // PC shapes for the first this-many components (fewer if fewer exist)
  ProcrustesOptions procrustes;
  double pcaRelativeEigenvalueTolerance = 1e-12;  // see PcaOptions
  ThinPlateSplineOptions thinPlateSpline;
  int threads = 2;  // for the closest-point distances of the comparison; results do not depend on it
};

struct SpecimenScaling {
  double volume = 0.0;  // signed enclosed volume of the input remesh
  double scale = 1.0;   // 1 / ∛volume
};

struct MeanShape {
  std::string group;  // "all" for the grand mean
  std::vector<int> members;
  std::vector<Vec3> positions;                  // aligned, unit-volume space
  std::vector<std::optional<Vec3>> landmarks;   // mean of the members' aligned landmarks
  double volume = 0.0;                          // enclosed volume of the mean surface (close to, not exactly, 1)
  double area = 0.0;
};

struct PcShape {
  int component = 0;  // 0-based: PC(component + 1)
  std::vector<Vec3> plus;   // mean + k·√λ·v
  std::vector<Vec3> minus;  // mean − k·√λ·v
};

struct GroupComparison {
  std::string from;
  std::string to;
  // M_i = to-mean against M_R = from-mean: d = p_to − p_from, normals of the from-mean.
  SurfaceComparison fields;
  std::vector<std::string> tpsLandmarks;  // landmarks present in both means, used by the TPS
  double tpsMaxLandmarkError = 0.0;
  double tpsBendingEnergy = 0.0;
  std::vector<Vec3> tpsWarped;             // TPS(from-mean surface)
  DistanceStatistics tpsToTarget;          // TPS-warped from-mean → to-mean surface
  DistanceStatistics morphToTarget;        // consistent morph at t = 1 → to-mean surface (0)
};

struct ShapeAnalysisTimings {  // seconds, wall clock
  double validation = 0.0, scaling = 0.0, procrustes = 0.0, pca = 0.0, means = 0.0, comparison = 0.0, total = 0.0;
};

struct ShapeAnalysisResult {
  std::vector<std::string> ids, groups, landmarkNames;  // copied from the input
  std::vector<Triangle> triangles;                     // the shared connectivity
  std::vector<SpecimenScaling> scaling;
  ProcrustesResult procrustes;  // aligned positions (unit volume), transforms, residuals
  std::vector<std::vector<std::optional<Vec3>>> alignedLandmarks;  // T_i(s_i · landmark)
  PcaResult pca;
  double pcShapeStandardDeviations = 2.0;
  std::vector<PcShape> pcShapes;
  std::vector<MeanShape> groupMeans;  // order of first appearance
  MeanShape grandMean;
  std::optional<GroupComparison> comparison;
  std::string comparisonSkippedReason;  // set when comparison is empty (fewer than two groups)
  ShapeAnalysisTimings timings;
};

// Throws InvalidInputError for inconsistent input (sizes, connectivity, non-positive volume, unknown
// compare groups, too few or coplanar/coincident TPS landmarks), NumericalError when a method misses
// its tolerance, CancelledError when cancelled.
ShapeAnalysisResult analyzeShapes(const ShapeAnalysisInput& input, const ShapeAnalysisOptions& options = {},
                                  const Progress& progress = {});

// Writes into dir (created if needed), each file atomically:
//   pca/variance.csv, pca/scores.csv, pca/PC<k>_plus.ply, pca/PC<k>_minus.ply,
//   means/<group>.ply, means/all.ply, compare/<from>_to_<to>.ply, compare/<from>_to_<to>_tps.ply,
//   semilandmarks.csv, landmarks_aligned.csv.
// Group names become file names with every character outside [A-Za-z0-9._-] replaced by '_';
// InvalidInputError (before anything is written) when two groups, or a group and "all", collide.
// The files are independent and written on `threads` (the same bytes on any number).
void writeShapeAnalysisOutputs(const std::filesystem::path& dir, const ShapeAnalysisInput& input,
                               const ShapeAnalysisResult& result, int threads = 2);

// Every number of the analysis, for report.json (see docs/analysis.md for the layout).
nlohmann::json shapeAnalysisReport(const ShapeAnalysisResult& result);

// The file-name form of a group name used by writeShapeAnalysisOutputs.
std::string groupFileStem(const std::string& group);

}  // namespace ms
