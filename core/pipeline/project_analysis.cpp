#include "core/pipeline/project_analysis.h"

#include <algorithm>
#include <chrono>
#include <type_traits>

#include "core/common/errors.h"
#include "core/conformal/sphere_crowding.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/mesh/icosphere.h"
#include "core/pipeline/parallel_specimens.h"
#include "core/pipeline/sample_stages.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "core/pipeline/specimen_stages.h"

namespace ms {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Specimen ids become file names: refuse the ones that cannot be one.
bool isFileNameId(const std::string& id) {
  return !(id.empty() || id == "." || id == ".." || id.find_first_of("/\\:*?\"<>|") != std::string::npos ||
           id.find('\0') != std::string::npos);
}

void requireFileNameIds(const Project& project) {
  std::string list;
  for (const SpecimenEntry& s : project.specimens)
    if (!isFileNameId(s.id)) list += (list.empty() ? "'" : ", '") + s.id + "'";
  if (!list.empty())
    throw InvalidInputError("Project " + project.file.string() + ": specimen ids " + list +
                            " cannot be used as output file names (no / \\ : * ? \" < > |).");
}

void requireSamplingLevel(const Project& project, int level) {
  if (level < 0 || level > kMaxIcosphereLevel)
    throw InvalidInputError("Project " + project.file.string() + ": sampling_level " + std::to_string(level) +
                            " is outside 0.." + std::to_string(kMaxIcosphereLevel) + ".");
}

bool isMapFailure(const std::optional<FailedSpecimen>& failure) {
  return failure && (failure->stage == "conformal_map" || failure->stage == "landmark_images");
}

// A flow is current when it was computed from exactly these inputs.
bool sameFlowInputs(const SpecimenFlow& a, const SpecimenFlow& b) {
  return a.rotation == b.rotation && a.sources == b.sources && a.targets == b.targets && a.kernelWidth == b.kernelWidth;
}

void addCounts(StepCounts& total, const StepCounts& part) {
  total.loads += part.loads;
  total.conformalMaps += part.conformalMaps;
  total.cachedMaps += part.cachedMaps;
  total.landmarkImages += part.landmarkImages;
  total.alignments += part.alignments;
  total.flows += part.flows;
  total.remeshes += part.remeshes;
  total.shapeAnalyses += part.shapeAnalyses;
}

SpecimenResults& findSpecimen(std::vector<SpecimenResults>& specimens, const std::string& id, size_t* index) {
  for (size_t i = 0; i < specimens.size(); ++i)
    if (specimens[i].entry.id == id) {
      if (index != nullptr) *index = i;
      return specimens[i];
    }
  throw InvalidInputError("The project has no specimen '" + id + "'.");
}

}  // namespace

// What update() still has to do, beside what it finds by comparing inputs (flows).
struct ProjectAnalysis::State {
  struct Stale {
    bool load = true;    // read, check, project landmarks (then everything below)
    bool images = true;  // landmark images on the sphere (the map itself is stale iff absent)
    // Landmarks set before the specimen was loaded: they replace the file's after loading.
    std::optional<std::vector<std::optional<SurfacePoint>>> pendingLandmarks;
  };
  std::vector<Stale> stale;  // parallel to results_.specimens
  bool alignment = true;
  bool analysis = true;
  int remeshLevel = -1;  // the level the remeshes were made at
  bool refinement = true;     // the refinement must be re-run (a remesh changed)
  int refinedIterations = 0;  // the settings.refinement it was made with
  TriangleMesh samplingSphere;
  int samplingSphereLevel = -1;
  bool released = false;  // a batch update released the surfaces (keepSurfaces == false)
};

std::vector<const SpecimenResults*> ProjectResults::corresponded() const {
  std::vector<const SpecimenResults*> list;
  for (const SpecimenResults& s : specimens)
    if (s.corresponded()) list.push_back(&s);
  return list;
}

ShapeAnalysisInput ProjectResults::shapeAnalysisInput(const ProjectSettings& settings) const {
  ShapeAnalysisInput input;
  input.landmarkNames = landmarkNames;
  const std::vector<const SpecimenResults*> list = corresponded();
  for (const SpecimenResults* specimen : list) {
    input.ids.push_back(specimen->entry.id);
    input.groups.push_back(specimen->entry.group);
    input.landmarks.push_back(specimen->input.landmarkPositions);
  }
  // Streamed from the remeshes held here, one copy at a time (they share the icosphere's triangles).
  if (!list.empty()) {
    const TriangleMesh& first = list.front()->outputRemesh().remesh;
    input.streamed = StreamedRemeshes{first.triangles, first.vertexCount(),
                                      [list](std::size_t i) { return list.at(i)->outputRemesh().remesh.vertices; }};
  }
  setComparison(input, settings);
  return input;
}

ProjectAnalysis::ProjectAnalysis(Project project, ProjectAnalysisOptions options)
    : project_(std::move(project)), options_(std::move(options)), state_(std::make_unique<State>()) {
  if (project_.specimens.empty()) throw InvalidInputError("Project " + project_.file.string() + " has no specimens.");
  if (project_.landmarks.names.size() < 2)
    throw InvalidInputError("Project " + project_.file.string() + " needs at least two landmarks in its template.");
  requireFileNameIds(project_);
  requireSamplingLevel(project_, project_.settings.samplingLevel);
  for (const SpecimenEntry& entry : project_.specimens) {
    results_.specimens.emplace_back();
    results_.specimens.back().entry = entry;
  }
  state_->stale.resize(results_.specimens.size());
}

ProjectAnalysis::~ProjectAnalysis() = default;

bool ProjectAnalysis::upToDate() const {
  for (const State::Stale& s : state_->stale)
    if (s.load || s.images) return false;
  const int refinement = project_.settings.refinementIterations;
  const bool refinementCurrent = refinement == 0 || (!state_->refinement && state_->refinedIterations == refinement);
  return !state_->alignment && !(options_.shapeAnalysis && state_->analysis) &&
         state_->remeshLevel == project_.settings.samplingLevel && refinementCurrent;
}

void ProjectAnalysis::setLandmarks(const std::string& specimenId, const std::vector<std::optional<SurfacePoint>>& points) {
  size_t index = 0;
  SpecimenResults& specimen = findSpecimen(results_.specimens, specimenId, &index);
  if (state_->stale[index].load) {
    state_->stale[index].pendingLandmarks = points;  // checked against the surface once it is read
    return;
  }
  if (state_->released)
    throw InvalidInputError("These results were computed without keeping the surfaces (a batch run): "
                            "landmarks cannot be edited.");
  pipeline::placeLandmarks(specimen, points, project_.landmarks);
  specimen.sphereLandmarks.clear();
  if (specimen.failure && specimen.failure->stage != "conformal_map") specimen.failure.reset();
  state_->stale[index].images = true;
  state_->alignment = true;
  state_->analysis = true;
}

void ProjectAnalysis::moveLandmark(const std::string& specimenId, int landmarkIndex,
                                   const std::optional<SurfacePoint>& point) {
  const SpecimenResults& specimen = findSpecimen(results_.specimens, specimenId, nullptr);
  if (landmarkIndex < 0 || landmarkIndex >= project_.landmarks.size())
    throw InvalidInputError("Landmark index " + std::to_string(landmarkIndex) + " is outside the template's 0.." +
                            std::to_string(project_.landmarks.size() - 1) + ".");
  size_t index = 0;
  findSpecimen(results_.specimens, specimenId, &index);
  if (state_->stale[index].load && !state_->stale[index].pendingLandmarks)
    throw InvalidInputError("Specimen '" + specimenId +
                            "' is not loaded yet: set all its landmarks (setLandmarks) or run update() first.");
  std::vector<std::optional<SurfacePoint>> points =
      state_->stale[index].pendingLandmarks ? *state_->stale[index].pendingLandmarks : specimen.input.landmarkPoints;
  points.resize(project_.landmarks.names.size());
  points[landmarkIndex] = point;
  setLandmarks(specimenId, points);
}

void ProjectAnalysis::addSpecimen(const SpecimenEntry& entry) {
  if (!isFileNameId(entry.id))
    throw InvalidInputError("Specimen id '" + entry.id + "' cannot be used as an output file name (no / \\ : * ? \" < > |).");
  for (const SpecimenEntry& s : project_.specimens)
    if (s.id == entry.id) throw InvalidInputError("The project already has a specimen '" + entry.id + "'.");
  project_.specimens.push_back(entry);
  results_.specimens.emplace_back();
  results_.specimens.back().entry = entry;
  state_->stale.emplace_back();
  state_->alignment = true;
  state_->analysis = true;
}

void ProjectAnalysis::removeSpecimen(const std::string& specimenId) {
  size_t index = 0;
  findSpecimen(results_.specimens, specimenId, &index);
  project_.specimens.erase(project_.specimens.begin() + static_cast<long>(index));
  results_.specimens.erase(results_.specimens.begin() + static_cast<long>(index));
  state_->stale.erase(state_->stale.begin() + static_cast<long>(index));
  state_->alignment = true;
  state_->analysis = true;
}

void ProjectAnalysis::setSettings(const ProjectSettings& settings) {
  requireSamplingLevel(project_, settings.samplingLevel);
  if (settings.kernelWidth != project_.settings.kernelWidth ||
      settings.kernelSelection != project_.settings.kernelSelection)
    state_->alignment = true;
  state_->analysis = true;
  project_.settings = settings;
}

// One update(), step by step as in the method (Specht, Lebrun & Zollikofer 2007, steps 1-7); each
// step runs only for what is stale and records its wall time.
struct ProjectAnalysis::Update {
  const Progress& progress;
  StepCounts& counts;
  StageSeconds& stageSeconds;
  State& state;
  std::vector<SpecimenResults>& specimens;
  const Project& project_;
  const ProjectAnalysisOptions& options_;
  ProjectResults& results_;
  const std::vector<std::string>& names;
  const int workers;
  const int samplingLevel;
  const double analysisEnd;

  Update(ProjectAnalysis& analysis, const Progress& p, StepCounts& c, StageSeconds& seconds)
      : progress(p), counts(c), stageSeconds(seconds), state(*analysis.state_),
        specimens(analysis.results_.specimens), project_(analysis.project_), options_(analysis.options_),
        results_(analysis.results_), names(analysis.project_.landmarks.names), workers(std::max(1, options_.workers)),
        samplingLevel(project_.settings.samplingLevel), analysisEnd(options_.shapeAnalysis ? 0.97 : 1.0) {}

  // Runs `step` and records its wall time under `name`.
  template <typename Step>
  auto timed(const char* name, Step step) {
    const auto start = Clock::now();
    if constexpr (std::is_void_v<decltype(step())>) {
      step();
      stageSeconds.emplace_back(name, since(start));
    } else {
      auto result = step();
      stageSeconds.emplace_back(name, since(start));
      return result;
    }
  }

  // Step 1: read, check and project the landmarks of what is new.
  void loadChangedSpecimens() {
    std::vector<int> toLoad;
    for (size_t i = 0; i < specimens.size(); ++i)
      if (state.stale[i].load) toLoad.push_back(static_cast<int>(i));
    pipeline::forEachSpecimen(static_cast<int>(toLoad.size()), workers, progress.sub(0.0, 0.1), "checking",
                              [&](int k, const Progress& p) {
                                SpecimenResults& s = specimens[toLoad[k]];
                                s.map.reset();
                                s.sphereLandmarks.clear();
                                s.flow.reset();
                                s.remesh.reset();
                                s.failure.reset();
                                pipeline::loadAndCheckSpecimen(s, project_.landmarks, options_.loadMesh, p);
                                const auto& pending = state.stale[toLoad[k]].pendingLandmarks;
                                if (pending && s.input.meshProblems.empty()) {
                                  try {
                                    pipeline::placeLandmarks(s, *pending, project_.landmarks);
                                  } catch (const InvalidInputError& e) {
                                    s.input.problems.push_back(std::string("its landmarks cannot be used: ") +
                                                               e.what());
                                  }
                                }
                              });
    for (int i : toLoad) {
      state.stale[i] = State::Stale{false, true, std::nullopt};
      state.alignment = true;
      ++counts.loads;
    }
  }

  // Every invalid specimen named at once, before any mapping, unless they are skipped.
  void requireValidSpecimens() {
    const bool skipInvalid = options_.skipInvalid.value_or(project_.settings.skipInvalid);
    results_.skipped.clear();
    int valid = 0;
    for (const SpecimenResults& s : specimens) {
      if (s.valid()) ++valid;
      else results_.skipped.push_back({s.entry.id, s.input.problems});
    }
    if (!results_.skipped.empty() && !skipInvalid) {
      std::string message = std::to_string(results_.skipped.size()) + " of " + std::to_string(specimens.size()) +
                            " specimens of " + project_.file.string() + " are invalid (nothing was computed):";
      for (const SkippedSpecimen& s : results_.skipped)
        for (const std::string& r : s.reasons) message += "\n  " + s.id + ": " + r;
      message += "\nFix them, or skip them with settings.skip_invalid / --skip-invalid.";
      throw InvalidInputError(message);
    }
    if (valid < 2)
      throw InvalidInputError("Project " + project_.file.string() + " has " + std::to_string(valid) +
                              " valid specimen(s); a consensus needs at least two.");
  }

  // The failures so far, project order, and the rule that at least two specimens must survive.
  void requireTwoSurvivors() {
    results_.failed.clear();
    int survivors = 0;
    for (const SpecimenResults& s : specimens) {
      if (!s.valid()) continue;
      if (s.failure) results_.failed.push_back(*s.failure);
      else ++survivors;
    }
    if (survivors >= 2) return;
    std::string message = "Project " + project_.file.string() + ": " + std::to_string(survivors) + " of " +
                          std::to_string(specimens.size()) +
                          " specimens could be mapped; a consensus needs at least two (nothing was written).";
    bool numerical = false;
    for (const FailedSpecimen& f : results_.failed) {
      message += "\n  " + f.id + " (" + f.stage + "): " + f.message;
      numerical = numerical || f.numerical;
    }
    if (numerical) throw NumericalError(message);
    throw InvalidInputError(message);
  }

  // Step 2: spherical conformal maps f_i (cache first) and the landmark images f_i(l_ij).
  void mapChangedSpecimens() {
    SphericalConformalMapOptions conformal = options_.conformal;
    if (workers > 1 && conformal.threads == 0) conformal.threads = 1;  // the workers already fill the cores
    std::vector<int> toMap;
    std::vector<std::size_t> mapBytes;
    for (size_t i = 0; i < specimens.size(); ++i) {
      const SpecimenResults& s = specimens[i];
      if (s.valid() && !isMapFailure(s.failure) && (!s.map || state.stale[i].images)) {
        toMap.push_back(static_cast<int>(i));
        mapBytes.push_back(s.map ? 0 : pipeline::estimatedSpecimenBytes(s.input.vertexCount));
      }
    }
    std::vector<const TriangleMesh*> unmapped;
    for (int i : toMap)
      if (!specimens[i].map) unmapped.push_back(&specimens[i].input.surface);
    pipeline::SharedConnectivityMappers mappers(unmapped, conformal);
    std::vector<char> computed(toMap.size(), 0), cached(toMap.size(), 0);
    pipeline::forEachSpecimen(
        static_cast<int>(toMap.size()), workers, progress.sub(0.1, 0.55), "conformal maps",
        [&](int k, const Progress& p) {
          SpecimenResults& s = specimens[toMap[k]];
          pipeline::isolateSpecimenFailure(s, [&](std::string& stage) {
            const auto mapStart = Clock::now();
            if (!s.map) {
              stage = "conformal_map";
              s.map = pipeline::mapSpecimenToSphere(s, conformal, options_.cache.get(), &mappers, p);
              (s.map->fromCache ? cached : computed)[k] = 1;
              // Parts of the surface too crowded on the sphere for the sampling level get no semilandmark.
              const std::string crowded = crowdingWarning(
                  measureSphereCrowding(s.input.surface, s.map->sphere, project_.settings.samplingLevel));
              if (!crowded.empty()) s.input.warnings.push_back("conformal map: " + crowded);
            }
            stage = "landmark_images";
            s.sphereLandmarks = pipeline::landmarkImagesOnSphere(s, names);
            s.seconds.erase(std::remove_if(s.seconds.begin(), s.seconds.end(),
                                           [](const auto& e) { return e.first == "conformal_map"; }),
                            s.seconds.end());
            s.seconds.emplace_back("conformal_map", since(mapStart));
          });
        },
        mapBytes, options_.memoryBudgetBytes);
    for (size_t k = 0; k < toMap.size(); ++k) {
      state.stale[toMap[k]].images = false;
      counts.conformalMaps += computed[k];
      counts.cachedMaps += cached[k];
      ++counts.landmarkImages;
      state.alignment = true;
    }
  }

  // Step 3: spherical Procrustes: rotations g_i and the canonically oriented consensus c_j of every
  // specimen mapped so far (project order). Returns those specimens.
  std::vector<int> alignSample() {
    std::vector<int> mapped;
    for (size_t i = 0; i < specimens.size(); ++i)
      if (specimens[i].valid() && !isMapFailure(specimens[i].failure)) mapped.push_back(static_cast<int>(i));
    if (state.alignment || !results_.alignment) {
      SphericalLandmarkSets sets;
      SphericalProcrustesOptions gpaOptions;
      gpaOptions.landmarkNames = names;
      for (int i : mapped) {
        sets.push_back(specimens[i].sphereLandmarks);
        gpaOptions.specimenNames.push_back(specimens[i].entry.id);
      }
      SampleAlignment alignment;
      alignment.procrustes = alignSphericalLandmarks(sets, gpaOptions, progress.sub(0.55, 0.56));
      alignment.specimenIds = gpaOptions.specimenNames;
      std::vector<const SpecimenResults*> mappedSpecimens;
      for (int i : mapped) mappedSpecimens.push_back(&specimens[i]);
      pipeline::chooseSampleKernelWidth(alignment, mappedSpecimens, project_.settings, options_.lddmm, workers,
                                        progress.sub(0.56, 0.58));
      results_.alignment = std::move(alignment);
      for (size_t k = 0; k < mapped.size(); ++k)
        specimens[mapped[k]].procrustesResidual = results_.alignment->procrustes.specimenResidual[k];
      // The flows' failures depend on the alignment: they are tried again with the new one.
      for (int i : mapped)
        if (specimens[i].failure) specimens[i].failure.reset();
      state.alignment = false;
      ++counts.alignments;
    }
    return mapped;
  }

  // Steps 4-6: LDDMM d_i, h_i = d_i o g_i o f_i and the resampling, where their inputs changed.
  void correspondChangedSpecimens(const std::vector<int>& mapped) {
    if (state.samplingSphereLevel != samplingLevel) {
      state.samplingSphere = makeIcosphere(samplingLevel);
      state.samplingSphereLevel = samplingLevel;
    }
    results_.samplingLevel = samplingLevel;
    results_.samplingVertices = state.samplingSphere.vertexCount();
    const SampleAlignment& alignment = *results_.alignment;
    struct FlowJob {
      int specimen;
      std::optional<SpecimenFlow> inputs;  // set: the flow must be computed from these
    };
    std::vector<FlowJob> jobs;
    std::vector<std::size_t> jobBytes;
    for (size_t k = 0; k < mapped.size(); ++k) {
      SpecimenResults& s = specimens[mapped[k]];
      if (s.failure) continue;  // failed with the current alignment (tried again with a new one)
      SpecimenFlow inputs = pipeline::flowInputs(s, alignment.procrustes.rotations[k], alignment.procrustes.consensus,
                                                 alignment.kernelWidth);
      const bool flowCurrent = s.flow && sameFlowInputs(*s.flow, inputs);
      const bool remeshCurrent = flowCurrent && s.remesh && state.remeshLevel == samplingLevel;
      if (flowCurrent && remeshCurrent) continue;
      jobs.push_back({mapped[k], flowCurrent ? std::nullopt : std::optional<SpecimenFlow>(std::move(inputs))});
      // The flow and the resampling need far less memory than the map.
      jobBytes.push_back(pipeline::estimatedSpecimenBytes(s.input.vertexCount) / 4);
    }
    std::vector<char> flowed(jobs.size(), 0);
    pipeline::forEachSpecimen(
        static_cast<int>(jobs.size()), workers, progress.sub(0.58, refineBegin()), "correspondence",
        [&](int k, const Progress& p) {
          SpecimenResults& s = specimens[jobs[k].specimen];
          pipeline::isolateSpecimenFailure(s, [&](std::string& stage) {
            s.remesh.reset();
            if (jobs[k].inputs) {
              s.flow.reset();
              SpecimenFlow flow = std::move(*jobs[k].inputs);
              s.seconds.erase(std::remove_if(s.seconds.begin(), s.seconds.end(),
                                             [](const auto& e) { return e.first.rfind("lddmm", 0) == 0; }),
                              s.seconds.end());
              pipeline::flowSpecimen(s, flow, names, options_.lddmm, s.seconds, stage, p.sub(0.0, 0.6));
              s.flow = std::move(flow);
              flowed[k] = 1;
            }
            stage = "resampling";
            const auto remeshStart = Clock::now();
            s.remesh = pipeline::remeshSpecimen(s, state.samplingSphere, p.sub(0.6, 0.95));
            s.seconds.erase(std::remove_if(s.seconds.begin(), s.seconds.end(),
                                           [](const auto& e) { return e.first == "resampling"; }),
                            s.seconds.end());
            s.seconds.emplace_back("resampling", since(remeshStart));
          });
          if (s.failure) {
            s.flow.reset();
            s.remesh.reset();
            return;
          }
          if (!refining()) finishSpecimen(s);
          p.step(1.0, "done " + s.entry.id);
        },
        jobBytes, options_.memoryBudgetBytes);
    for (size_t k = 0; k < jobs.size(); ++k) {
      counts.flows += flowed[k];
      counts.remeshes += specimens[jobs[k].specimen].remesh.has_value();
      state.analysis = true;
      state.refinement = true;
    }
    state.remeshLevel = samplingLevel;
    if (!options_.keepSurfaces && !jobs.empty()) state.released = true;
  }

  bool refining() const { return project_.settings.refinementIterations > 0; }
  double refineBegin() const { return refining() ? 0.58 + 0.6 * (analysisEnd - 0.58) : analysisEnd; }

  // The specimen is final: the batch run writes its files, then only what the report and the
  // analysis need stays (bounded memory on large samples).
  void finishSpecimen(SpecimenResults& s) {
    if (options_.onSpecimenRemeshed) options_.onSpecimenRemeshed(s);
    if (!options_.keepSurfaces) {
      s.input.surface = {};
      s.map->sphere = {};
      s.flow->mapped = {};
      if (s.refinement) s.refinement->mapped = {};
    }
  }

  // Step 6b (settings.refinement): the group-wise sliding of every corresponded specimen, from
  // its unrefined flow and remesh, whenever one of them changed; then the specimens are final.
  void refineChangedSample() {
    std::vector<SpecimenResults*> corresponded;
    for (SpecimenResults& s : specimens)
      if (s.corresponded()) corresponded.push_back(&s);
      else s.refinement.reset();
    if (!refining()) {
      for (SpecimenResults* s : corresponded) s->refinement.reset();
      state.refinement = false;
      return;
    }
    if (!state.refinement && state.refinedIterations == project_.settings.refinementIterations) return;
    pipeline::refineSample(corresponded, state.samplingSphere, results_.alignment->procrustes.consensus,
                           project_.settings.refinementIterations, workers, progress.sub(refineBegin(), analysisEnd));
    for (SpecimenResults* s : corresponded) finishSpecimen(*s);
    state.refinement = false;
    state.refinedIterations = project_.settings.refinementIterations;
    state.analysis = true;
    if (!options_.keepSurfaces) state.released = true;
  }

  // Step 7: the shape analysis of the corresponded remeshes, when they or the settings changed.
  bool analysisStale() const { return options_.shapeAnalysis && (state.analysis || !results_.analysis); }
  void analyseShapes() {
    results_.analysis.reset();
    results_.analysis = analyzeShapes(results_.shapeAnalysisInput(project_.settings), options_.analysis,
                                      progress.sub(analysisEnd, 1.0));
    state.analysis = false;
    ++counts.shapeAnalyses;
  }
};

void ProjectAnalysis::update(const Progress& progress) {
  const auto updateStart = Clock::now();
  StepCounts counts;
  StageSeconds stageSeconds;
  struct CountOnExit {  // counts are kept even when a step throws (cancelled, too few specimens)
    ProjectAnalysis& self;
    StepCounts& counts;
    ~CountOnExit() {
      self.lastCounts_ = counts;
      addCounts(self.totalCounts_, counts);
    }
  } countOnExit{*this, counts};
  if (state_->released && !upToDate())
    throw InvalidInputError("These results were computed without keeping the surfaces (a batch run) and cannot be "
                            "updated; analyse the project again.");
  results_.projectFile = project_.file;
  results_.landmarkNames = project_.landmarks.names;
  results_.landmarkTemplate = project_.landmarks;
  results_.workers = std::max(1, options_.workers);
  results_.refinementIterations = project_.settings.refinementIterations;

  Update step(*this, progress, counts, stageSeconds);
  step.timed("load_and_check", [&] {
    step.loadChangedSpecimens();
    step.requireValidSpecimens();
  });
  step.timed("conformal_maps", [&] {
    step.mapChangedSpecimens();
    step.requireTwoSurvivors();
  });
  const std::vector<int> mapped = step.timed("spherical_procrustes", [&] { return step.alignSample(); });
  // The consensus stays the one of every specimen that reached the Procrustes step: the survivors
  // are still mapped onto one common target.
  step.timed("correspondence", [&] {
    step.correspondChangedSpecimens(mapped);
    step.requireTwoSurvivors();
  });
  if (step.refining()) step.timed("refinement", [&] { step.refineChangedSample(); });
  else step.refineChangedSample();  // drops refinements of an earlier setting
  if (step.analysisStale()) step.timed("analysis", [&] { step.analyseShapes(); });
  stageSeconds.emplace_back("wall", since(updateStart));
  results_.stageSeconds = std::move(stageSeconds);
  progress.step(1.0, "analysis up to date");
}

}  // namespace ms
