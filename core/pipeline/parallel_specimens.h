#pragma once
// Runs one job per specimen on a few threads. Each job writes only its own result slot, so the
// results do not depend on scheduling; the first failure (lowest specimen index among the jobs that
// ran) is rethrown after every thread has stopped. Progress of the jobs is merged into one stream.
#include <functional>
#include <string>

#include "core/common/progress.h"

namespace ms::pipeline {

// job(index, progress) for index in [0, count). `stage` labels the merged progress.
void forEachSpecimen(int count, int workers, const Progress& progress, const std::string& stage,
                     const std::function<void(int index, const Progress& progress)>& job);

}  // namespace ms::pipeline
