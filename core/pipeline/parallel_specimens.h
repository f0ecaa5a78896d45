#pragma once
// Runs one job per specimen on a few threads. Each job writes only its own result slot, so the
// results do not depend on scheduling; the first failure (lowest specimen index among the jobs that
// ran) is rethrown after every thread has stopped. Progress of the jobs is merged into one stream.
#include <functional>
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/progress.h"

namespace ms::pipeline {

// job(index, progress) for index in [0, count). `stage` labels the merged progress.
void forEachSpecimen(int count, int workers, const Progress& progress, const std::string& stage,
                     const std::function<void(int index, const Progress& progress)>& job);

// The same, with at most `budgetBytes` of jobs in flight at once, job i weighing bytes[i] (one job
// always runs, however heavy): big specimens then wait for each other instead of exhausting memory.
void forEachSpecimen(int count, int workers, const Progress& progress, const std::string& stage,
                     const std::function<void(int index, const Progress& progress)>& job,
                     const std::vector<std::size_t>& bytes, std::size_t budgetBytes);

}  // namespace ms::pipeline
