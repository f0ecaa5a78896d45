#pragma once
// Deterministic data parallelism for loops over mesh elements.
//
// [0, count) is cut into chunks of a fixed size that does not depend on the number of threads;
// each chunk is processed by exactly one thread and partial results are combined in chunk order.
// So a reduction gives the same bits with 1, 2 or 16 threads (the brief's determinism rule), and a
// loop that writes only its own elements is trivially independent of scheduling.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ms {

// Threads to use for one data-parallel loop: the hardware's, at most 8, at least 1.
inline int hardwareThreadCount() {
  const unsigned hardware = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp(hardware, 1u, 8u));
}

// Elements per chunk for loops over triangles or vertices: large enough that a chunk costs far more
// than handing it out, small enough to balance 2-8 threads on meshes of ~10k elements.
constexpr std::int64_t kMeshChunkSize = 4096;

// body(begin, end, chunk) for every chunk [begin, end) of [0, count), on up to `threads` threads.
// The first exception (lowest chunk) is rethrown after every thread has stopped.
template <class Body>
void parallelForChunks(std::int64_t count, int threads, Body&& body, std::int64_t chunkSize = kMeshChunkSize) {
  if (count <= 0) return;
  const std::int64_t chunks = (count + chunkSize - 1) / chunkSize;
  const int workers = static_cast<int>(std::min<std::int64_t>(std::max(threads, 1), chunks));
  if (workers == 1) {
    for (std::int64_t c = 0; c < chunks; ++c) body(c * chunkSize, std::min(count, (c + 1) * chunkSize), c);
    return;
  }
  std::atomic<std::int64_t> next{0};
  std::mutex failureMutex;
  std::int64_t failedChunk = chunks;
  std::exception_ptr failure;
  const auto work = [&] {
    for (std::int64_t c = next++; c < chunks; c = next++) {
      try {
        body(c * chunkSize, std::min(count, (c + 1) * chunkSize), c);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failureMutex);
        if (c < failedChunk) {
          failedChunk = c;
          failure = std::current_exception();
        }
        next = chunks;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
}

// body(i) for every i in [0, count); body must write only data owned by element i.
template <class Body>
void parallelFor(std::int64_t count, int threads, Body&& body, std::int64_t chunkSize = kMeshChunkSize) {
  parallelForChunks(
      count, threads,
      [&](std::int64_t begin, std::int64_t end, std::int64_t) {
        for (std::int64_t i = begin; i < end; ++i) body(i);
      },
      chunkSize);
}

// Reduction: partial(begin, end) -> T per chunk, then combine(a, b) over the chunks in order,
// starting from `identity`. Bit-identical for every thread count.
template <class T, class Partial, class Combine>
T parallelReduce(std::int64_t count, int threads, const T& identity, Partial&& partial, Combine&& combine,
                 std::int64_t chunkSize = kMeshChunkSize) {
  if (count <= 0) return identity;
  const std::int64_t chunks = (count + chunkSize - 1) / chunkSize;
  std::vector<T> partials(static_cast<size_t>(chunks), identity);
  parallelForChunks(
      count, threads,
      [&](std::int64_t begin, std::int64_t end, std::int64_t chunk) { partials[chunk] = partial(begin, end); },
      chunkSize);
  T total = identity;
  for (const T& value : partials) total = combine(total, value);
  return total;
}

// Sum of term(i) over [0, count), accumulated per chunk in index order.
template <class Term>
double parallelSum(std::int64_t count, int threads, Term&& term, std::int64_t chunkSize = kMeshChunkSize) {
  return parallelReduce(
      count, threads, 0.0,
      [&](std::int64_t begin, std::int64_t end) {
        double sum = 0.0;
        for (std::int64_t i = begin; i < end; ++i) sum += term(i);
        return sum;
      },
      [](double a, double b) { return a + b; }, chunkSize);
}

}  // namespace ms
