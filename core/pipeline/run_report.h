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
  double kernelWidth = 0.0;
  bool kernelWidthFromSettings = false;
  int samplingLevel = 7;
  int samplingVertices = 0;
  int workers = 1;
  std::vector<std::pair<std::string, double>> stageSeconds;
};

nlohmann::json buildRunReport(const RunFacts& facts, const std::vector<SpecimenWork>& specimens,
                              const std::vector<SkippedSpecimen>& skipped);

}  // namespace ms::pipeline
