#pragma once
// report.json of the run pipeline (layout documented in docs/correspondence.md).
#include <nlohmann/json.hpp>

#include "core/pipeline/project_analysis.h"

namespace ms::pipeline {

// Per corresponded specimen: landmarks, conformal quality, Procrustes residual, LDDMM, folds,
// resampling, timings; "skipped" and "failed" lists, "status", totals (totals.seconds from
// results.stageSeconds). Without "analysis" (the shape analysis adds it).
nlohmann::json buildRunReport(const ProjectResults& results);

}  // namespace ms::pipeline
