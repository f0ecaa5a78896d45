#pragma once
// Shared fixtures of the pipeline tests.
#include <filesystem>

#include "core/project/project.h"
#include "core/sample/sample_project.h"

namespace ms::test {

// The bundled sample at its smallest: 2 + 2 specimens of 2,562 vertices.
inline Project smallSample(const std::filesystem::path& dir, int samplingLevel) {
  SampleOptions options;
  options.specimensPerGroup = 2;
  options.meshLevel = 4;
  Project project = loadProject(writeSampleProject(dir, options).projectFile);
  project.settings.samplingLevel = samplingLevel;
  return project;
}

// A hidden entry (such as a staging folder ".DIR.incomplete-<pid>") left in `folder`.
inline bool hasHiddenLeftovers(const std::filesystem::path& folder) {
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().filename().string().rfind(".", 0) == 0) return true;
  return false;
}

}  // namespace ms::test
