#include "core/conformal/spherical_conformal_map.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "core/common/background_task.h"
#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/conformal/angle_polish.h"
#include "core/conformal/closed_surface_graph.h"
#include "core/conformal/conformal_refinement.h"
#include "core/conformal/convex_embedding.h"
#include "core/conformal/flash_steps.h"
#include "core/conformal/fold_untangling.h"
#include "core/conformal/local_conformal_polish.h"
#include "core/mesh/sphere_folds.h"
#include "core/conformal/mobius_centring.h"
#include "core/conformal/sparse_spd_solver.h"

namespace ms {
namespace {

class StageClock {
public:
  explicit StageClock(std::vector<std::pair<std::string, double>>& stages) : stages_(stages) {}
  void finish(const std::string& stage) {
    const auto now = std::chrono::steady_clock::now();
    stages_.emplace_back(stage, std::chrono::duration<double>(now - last_).count());
    last_ = now;
  }

private:
  std::vector<std::pair<std::string, double>>& stages_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::string formatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", value);
  return buffer;
}

void requireFiniteVertices(const TriangleMesh& surface) {
  for (int v = 0; v < surface.vertexCount(); ++v)
    if (!surface.vertices[v].allFinite())
      throw InvalidInputError("Vertex " + std::to_string(v) + " has a non-finite coordinate.");
}

// FLASH south-pole step (Choi, Lam & Lui 2015, Sec. 3.2) on `sphere`, kept only when it folds no
// more triangles than the harmonic north-pole step left: the Beltrami system has no positivity
// guarantee on a poor triangulation (the refinement then lowers the north-step map's distortion).
void applySouthPoleStep(const TriangleMesh& surface, const ClosedSurfaceGraph& graph, double fixedFraction,
                        std::vector<Vec3>& sphere, std::vector<std::string>& notes) {
  const int northFolds = countSphericalFolds(surface.triangles, sphere);
  const std::vector<Vec3> northSphere = sphere;
  const SouthPoleStepResult south = flashSouthPoleStep(surface, graph, fixedFraction, sphere);
  if (const int southFolds = countSphericalFolds(surface.triangles, sphere); southFolds > northFolds) {
    notes.push_back("The south-pole Beltrami step would have folded " + std::to_string(southFolds) +
                    " triangles (the harmonic step folded " + std::to_string(northFolds) + "); it was skipped.");
    sphere = northSphere;
  }
  if (south.attempts > 1)
    notes.push_back("The south-pole Beltrami solve needed " + std::to_string(south.fixedVertices) +
                    " fixed vertices (attempt " + std::to_string(south.attempts) + ").");
}

// Folded spherical triangles after the FLASH steps are repaired locally (local_conformal_polish.h:
// kernel untangling of single vertices, then Floater re-embedding of growing regions in a gnomonic
// chart, each followed by the MIPS barrier descent); the refinement never folds a triangle that is
// not folded, so a fold-free start gives a fold-free result. False when there was nothing to repair.
bool repairFolds(const TriangleMesh& surface, const ConformalRefinementSurface& refinementSurface,
                 std::vector<Vec3>& sphere, std::vector<std::string>& notes) {
  if (countSphericalFolds(surface.triangles, sphere) == 0) return false;
  LocalPolishOptions repair;
  repair.sweeps = 0;
  const LocalPolishResult repaired =
      polishSphericalMapLocally(surface.triangles, refinementSurface.cornerWeights, sphere, repair);
  notes.push_back("Fold repair: " + std::to_string(repaired.initialFolds) + " folded spherical triangles; " +
                  std::to_string(repaired.untangleMoves) + " single-vertex moves and " +
                  std::to_string(repaired.repairedRegions) + " re-embedded regions (" +
                  std::to_string(repaired.repairedVertices) + " vertices) left " + std::to_string(repaired.finalFolds) +
                  " folded.");
  return true;
}

// Nearly degenerate spherical triangles (shape quality below 1e-2: a later deformation of the
// sphere, the landmark flow, could turn them) are widened by local Tutte steps (fold_untangling.h).
// This costs S1_pial_lh 0.02 degrees (123 triangles), but at 1e-3 the landmark flow folds
// microradian slivers (test SliversWithAnglesOfAMicroradian...).
// True when a vertex moved; `noteUnmoved`: note it even when none could.
bool widenDegenerate(const TriangleMesh& surface, std::vector<Vec3>& sphere, std::vector<std::string>& notes,
                     bool noteUnmoved) {
  const FoldUntanglingResult untangled = untangleSphericalMap(surface.triangles, sphere);
  if (untangled.initialFolds + untangled.initialDegenerate == 0) return false;
  if (untangled.movedVertices == 0 && !noteUnmoved) return false;
  notes.push_back("Widening: " + std::to_string(untangled.initialFolds) + " folded and " +
                  std::to_string(untangled.initialDegenerate) + " degenerate spherical triangles; " +
                  std::to_string(untangled.movedVertices) + " vertex moves in " + std::to_string(untangled.sweeps) +
                  " sweeps left " + std::to_string(untangled.finalFolds) + " folded and " +
                  std::to_string(untangled.finalDegenerate) + " degenerate.");
  return untangled.movedVertices > 0;
}

// Postcondition for every caller: a map with a non-finite vertex is a failure, never an output.
void requireFiniteMap(const std::vector<Vec3>& sphere) {
  for (size_t v = 0; v < sphere.size(); ++v)
    if (!sphere[v].allFinite())
      throw NumericalError("The spherical map sends vertex " + std::to_string(v) + " to a point that is not finite.");
}

}  // namespace

// What the stages after the FLASH steps need of the surface alone; prepared while the sparse
// system's ordering runs on the other core.
struct PreparedSurface {
  ConformalQualityReference quality;
  ConformalRefinementSurface refinement;          // with the vertex stars
  std::vector<std::vector<int>> polishColourClasses;  // of the angle polish
};

static PreparedSurface prepareSurface(const TriangleMesh& surface, int threads) {
  PreparedSurface prepared{conformalQualityReference(surface), prepareConformalRefinement(surface, threads), {}};
  prepared.polishColourClasses = polishColourClasses(surface.triangles, prepared.refinement.stars);
  return prepared;
}

enum class Centring { Mobius, FoldSafe };

// Everything after the start map `sphere`: centring, fold repair and widening, refinement
// (`pinned`: the vertices whose rows the solver's factor holds fixed), the quality report.
// Centring::FoldSafe (for a fold-free start) centres by the radial projection from a point of the
// map's kernel, which turns no triangle, and uses the Möbius map only where that does not reach.
static void finishMap(const TriangleMesh& surface, const std::function<SurfaceSpdSolver&()>& analysedSolver,
                      const PreparedSurface& prepared, const SphericalConformalMapOptions& options,
                      const std::vector<int>& pinned, Centring centringKind, std::vector<Vec3> sphere,
                      StageClock& clock, SphericalMapResult& result, const Progress& progress) {
  const std::vector<double>& areas = prepared.quality.vertexAreas;
  MobiusCentringOptions centring;
  centring.tolerance = options.massCentreTolerance;
  centring.maxIterations = options.massCentreMaxIterations;
  const auto centre = [&] {
    if (!options.centreMass) return;
    if (centringKind == Centring::FoldSafe && countSphericalFolds(surface.triangles, sphere, options.threads) == 0) {
      const RadialCentringResult radial =
          centreByRadialProjection(surface.triangles, sphere, areas, centring.tolerance, centring.maxIterations);
      if (radial.converged) return;
      result.notes.push_back("The fold-safe centring reached " + formatNumber(radial.finalCentreNorm) +
                             "; a Möbius map finished it.");
    }
    centreOnSphere(sphere, areas, centring);
  };
  if (options.centreMass) {
    progress.step(0.6, "zero mass centre (Möbius)");
    centre();
    clock.finish("mobius_centring");
  }

  const bool repaired = repairFolds(surface, prepared.refinement, sphere, result.notes);
  if (widenDegenerate(surface, sphere, result.notes, true) || repaired) {
    centre();
    clock.finish("fold_repair");
  }

  if (options.refinementIterations > 0) {
    progress.step(0.65, "refining the conformal map");
    ConformalRefinementOptions refine;
    refine.iterations = options.refinementIterations;
    refine.relativeDecrease = options.refinementRelativeDecrease;
    refine.threads = options.threads;
    // `solver` still holds the north-step factorization: the preconditioner costs no new factor.
    const ConformalRefinementResult refined =
        refineSphericalConformalMap(surface, prepared.refinement, analysedSolver(), pinned, sphere, refine,
                                    progress.sub(0.65, 0.9));
    result.notes.push_back("Refinement: " + std::to_string(refined.iterations) +
                           " preconditioned steps lowered the conformal energy from " +
                           formatNumber(refined.initialEnergy) + " to " + formatNumber(refined.finalEnergy) + ".");
    centre();
    clock.finish("refinement");
  }
  if (options.anglePolishSweeps > 0) {
    progress.step(0.9, "matching the surface's angles");
    AnglePolishOptions polish;
    polish.sweeps = options.anglePolishSweeps;
    polish.threads = options.threads;
    const AnglePolishResult polished =
        polishCornerAngles(surface.triangles, prepared.refinement.stars, prepared.polishColourClasses,
                           prepared.quality.cornerAngles, sphere, polish);
    result.notes.push_back("Angle polish: " + std::to_string(polished.movedVertices) + " of " +
                           std::to_string(surface.vertexCount()) + " vertices moved.");
    centre();
    clock.finish("angle_polish");
  }
  // The refinement can thin a widened sliver again, and the centring's Möbius map can turn a
  // near-degenerate triangle: repair, widen and centre again.
  for (int round = 0; round < 3; ++round) {
    const bool repairedAgain = repairFolds(surface, prepared.refinement, sphere, result.notes);
    if (!widenDegenerate(surface, sphere, result.notes, false) && !repairedAgain) break;
    centre();
  }

  requireFiniteMap(sphere);

  progress.step(0.95, "measuring distortion");
  result.sphere.vertices = std::move(sphere);
  result.sphere.triangles = surface.triangles;
  result.quality = measureConformalQuality(surface, prepared.quality, result.sphere);
  clock.finish("quality");
  if (result.quality.foldedTriangles > 0)
    result.notes.push_back(std::to_string(result.quality.foldedTriangles) +
                           " spherical triangles are folded (orientation not positive).");
}

// Steps 1-4 on a checked surface (`graph`) with its analysed solver: FLASH north- and south-pole
// steps, then finishMap. Returns the north step's big triangle (the refinement pins its vertices).
static int mapCheckedSurface(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                             const std::function<SurfaceSpdSolver&()>& analysedSolver, const PreparedSurface& prepared,
                             const SphericalConformalMapOptions& options, StageClock& clock, SphericalMapResult& result,
                             const Progress& progress) {
  // FLASH's cotangent map even where its negative weights fold it: the folds are few and local and
  // are repaired below, whereas raising the weights everywhere (the embedding) costs distortion on
  // every surface with obtuse triangles (measured on S1_pial_lh: 8.1 against 2.0 degrees).
  NorthPoleStepOptions northOptions;
  northOptions.clampWeightsWhenFolded = options.clampFoldingWeights;
  NorthPoleStepResult north = flashNorthPoleStep(surface, graph, analysedSolver, northOptions);
  if (north.clampedWeights > 0)
    result.notes.push_back("The harmonic step raised " + std::to_string(north.clampedWeights) +
                           " negative cotangent weights (an embedding in the plane).");
  std::vector<Vec3> sphere = std::move(north.sphere);
  clock.finish("north_pole_step");

  progress.step(0.45, "Beltrami correction (FLASH south-pole step)");
  applySouthPoleStep(surface, graph, options.southPoleFixedFraction, sphere, result.notes);
  clock.finish("south_pole_step");

  const Triangle& big = surface.triangles[north.bigTriangle];
  finishMap(surface, analysedSolver, prepared, options, {big.begin(), big.end()}, Centring::Mobius, std::move(sphere),
            clock, result, progress);
  return north.bigTriangle;
}

// `candidate` replaces `result` when it folds fewer triangles; the notes say which was kept.
static void keepFewerFolds(SphericalMapResult& result, SphericalMapResult candidate, const std::string& earlierMap,
                           const std::string& candidateStart) {
  const int earlierFolds = result.quality.foldedTriangles, candidateFolds = candidate.quality.foldedTriangles;
  if (candidateFolds < earlierFolds) {
    candidate.notes.insert(candidate.notes.begin(), "This map starts from " + candidateStart + ": " + earlierMap +
                                                        " kept " + std::to_string(earlierFolds) + " folds after repair.");
    candidate.stageSeconds = std::move(result.stageSeconds);
    result = std::move(candidate);
  } else {
    result.notes.push_back("A start from " + candidateStart + " folded " + std::to_string(candidateFolds) +
                           " triangles, not fewer; " + earlierMap + " is kept.");
  }
}

// Where the repair of FLASH's folds does not succeed (protrusions crowded below what double
// precision orients, e.g. CGAL's camel.off), the map is computed again from the planar embedding
// (negative weights raised) and the one with fewer folds is kept, with a note.
static void retryWithEmbeddingStart(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                                    const std::function<SurfaceSpdSolver&()>& analysedSolver,
                                    const PreparedSurface& prepared, const SphericalConformalMapOptions& options,
                                    StageClock& clock, SphericalMapResult& result, const Progress& progress) {
  if (result.quality.foldedTriangles == 0 || options.clampFoldingWeights) return;
  SphericalConformalMapOptions embedding = options;
  embedding.clampFoldingWeights = true;
  SphericalMapResult second;
  mapCheckedSurface(surface, graph, analysedSolver, prepared, embedding, clock, second, progress);
  keepFewerFolds(result, std::move(second), "FLASH's repaired map", "the planar embedding");
}

// The last resort where both maps above keep folds (coarse meshes whose triangles are too large
// for the repair's gnomonic charts, such as libcgal-demo's u.off): a start that is fold-free by
// construction (convex_embedding.h), finished like the others; the map with fewer folds is kept.
static void retryWithConvexStart(const TriangleMesh& surface, const ClosedSurfaceGraph& graph, int bigTriangle,
                                 const std::function<SurfaceSpdSolver&()>& analysedSolver,
                                 const PreparedSurface& prepared, const SphericalConformalMapOptions& options,
                                 StageClock& clock, SphericalMapResult& result, const Progress& progress) {
  if (result.quality.foldedTriangles == 0) return;
  std::vector<Vec3> start;
  try {
    start = convexSphericalEmbedding(surface, graph, bigTriangle, prepared.quality.vertexAreas, options.massCentreTolerance,
                                     &prepared.refinement.cornerWeights)
                .sphere;  // fold-free (it throws otherwise) and centred where the radial centring reaches
  } catch (const NumericalError& error) {
    result.notes.push_back(std::string("No convex embedding could be tried: ") + error.what());
    return;
  }
  SphericalMapResult third;
  const Triangle& big = surface.triangles[bigTriangle];
  finishMap(surface, analysedSolver, prepared, options, {big.begin(), big.end()}, Centring::FoldSafe, std::move(start),
            clock, third, progress);
  keepFewerFolds(result, std::move(third), "the repaired map",
                 "a convex embedding (Tutte and Maxwell-Cremona, fold-free)");
}

// FLASH's map, then the fallbacks in order while folds remain.
static void mapWithFallbacks(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                             const std::function<SurfaceSpdSolver&()>& analysedSolver, const PreparedSurface& prepared,
                             const SphericalConformalMapOptions& options, StageClock& clock, SphericalMapResult& result,
                             const Progress& progress) {
  const int bigTriangle =
      mapCheckedSurface(surface, graph, analysedSolver, prepared, options, clock, result, progress);
  retryWithEmbeddingStart(surface, graph, analysedSolver, prepared, options, clock, result, progress);
  retryWithConvexStart(surface, graph, bigTriangle, analysedSolver, prepared, options, clock, result, progress);
}

SphericalMapResult computeSphericalConformalMap(const TriangleMesh& surface,
                                                const SphericalConformalMapOptions& options,
                                                const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  SphericalMapResult result;
  StageClock clock(result.stageSeconds);

  progress.step(0.0, "checking the surface");
  requireFiniteVertices(surface);
  // The fill-reducing ordering (symbolic analysis) needs only the vertex graph's pattern: with a
  // second core it runs while this thread checks the topology and assembles the first system,
  // which together take about as long.
  struct Analysis {
    VertexGraphPattern pattern;
    std::unique_ptr<SurfaceSpdSolver> solver;
  };
  BackgroundTask<Analysis> analysis(options.threads != 1 && hardwareThreadCount() > 1, [&surface, &options] {
    Analysis a{vertexGraphPattern(surface), nullptr};
    a.solver = std::make_unique<SurfaceSpdSolver>(a.pattern.vertexCount, a.pattern.columnStart, a.pattern.rowIndex);
    a.solver->setSolveThreads(options.threads);  // same bits on any number
    return a;
  });
  const ClosedSurfaceGraph graph = buildClosedSurfaceGraph(surface);
  clock.finish("topology");
  // Surface-only work for the later stages, done here while the ordering may still be running.
  const PreparedSurface prepared = prepareSurface(surface, options.threads);

  progress.step(0.1, "ordering the sparse system");
  SurfaceSpdSolver* solver = nullptr;
  const auto analysedSolver = [&]() -> SurfaceSpdSolver& {
    if (solver != nullptr) return *solver;
    Analysis& ready = analysis.get();
    if (ready.pattern.columnStart != graph.columnStart || ready.pattern.rowIndex != graph.rowIndex)
      throw NumericalError("Internal error: the solver's vertex graph differs from the checked surface's.");
    solver = ready.solver.get();
    clock.finish("symbolic_analysis");  // what is left of it once the first system is assembled
    return *solver;
  };
  mapWithFallbacks(surface, graph, analysedSolver, prepared, options, clock, result, progress);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.step(1.0, "spherical map done");
  return result;
}

SphericalConformalMapper::SphericalConformalMapper(const TriangleMesh& connectivity, SphericalConformalMapOptions options)
    : triangles_(connectivity.triangles), vertexCount_(connectivity.vertexCount()), options_(options) {
  auto graph = std::make_unique<ClosedSurfaceGraph>(buildClosedSurfaceGraph(connectivity));
  solver_ = std::make_unique<SurfaceSpdSolver>(*graph);  // the ordering: once for every map
  solver_->setSolveThreads(options_.threads);
  graph_ = std::move(graph);
}

SphericalConformalMapper::~SphericalConformalMapper() = default;

SphericalMapResult SphericalConformalMapper::map(const TriangleMesh& surface, const Progress& progress) {
  if (surface.vertexCount() != vertexCount_ || surface.triangles != triangles_)
    throw InvalidInputError("This conformal mapper was made for " + std::to_string(vertexCount_) + " vertices and " +
                            std::to_string(triangles_.size()) + " triangles; the surface has other triangles.");
  const auto start = std::chrono::steady_clock::now();
  SphericalMapResult result;
  StageClock clock(result.stageSeconds);
  progress.step(0.0, "checking the surface");
  requireFiniteVertices(surface);
  const PreparedSurface prepared = prepareSurface(surface, options_.threads);
  clock.finish("surface_data");
  SurfaceSpdSolver& solver = *solver_;
  const auto analysed = [&solver]() -> SurfaceSpdSolver& { return solver; };
  mapWithFallbacks(surface, *graph_, analysed, prepared, options_, clock, result, progress);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.step(1.0, "spherical map done");
  ++maps_;
  return result;
}

}  // namespace ms
