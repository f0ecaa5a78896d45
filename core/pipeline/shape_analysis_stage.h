#pragma once
// Step 7 appended to the `run` pipeline: the shape analysis of the consistent remeshes
// (core/analysis/shape_analysis.h), its files written into the run's output folder and its
// numbers into report.json under "analysis".
#include "core/analysis/shape_analysis.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/project/project.h"

namespace ms {

// The comparison comes from settings.compare {from, to}; without it, the first two groups in the
// order the specimens list them.
AnalysisStage shapeAnalysisStage(const ProjectSettings& settings, const ShapeAnalysisOptions& options = {});

// The analysis input of a finished correspondence run (groups, landmarks, and the remeshes streamed
// from `run`, which must outlive its use).
ShapeAnalysisInput shapeAnalysisInput(const CorrespondenceRun& run, const ProjectSettings& settings);

// input.compare from settings.compare (InvalidInputError when only one of from / to is set).
void setComparison(ShapeAnalysisInput& input, const ProjectSettings& settings);

}  // namespace ms
