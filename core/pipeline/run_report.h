#pragma once
// report.json of the run pipeline (layout documented in docs/correspondence.md).
#include <nlohmann/json.hpp>
#include <vector>

#include "core/correspondence/spherical_procrustes.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/specimen_stages.h"

namespace ms::pipeline {

struct RunFacts {
  const Project* project = nullptr;
  std::vector<std::string> landmarkNames;
  const SphericalProcrustesResult* gpa = nullptr;
  std::vector<std::string> gpaSpecimens;  // ids of the specimens the consensus was computed from
  double kernelWidth = 0.0;
  bool kernelWidthFromSettings = false;
  int samplingLevel = 7;
  int samplingVertices = 0;
  int workers = 1;
  std::vector<std::pair<std::string, double>> stageSeconds;
};

// `specimens`: the mapped ones; `skipped`: invalid, left out before mapping; `failed`: their
// computation failed (report "failed": [{id, stage, message}], "status": "partial").
nlohmann::json buildRunReport(const RunFacts& facts, const std::vector<SpecimenWork>& specimens,
                              const std::vector<SkippedSpecimen>& skipped, const std::vector<FailedSpecimen>& failed);

}  // namespace ms::pipeline
