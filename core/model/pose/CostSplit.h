#pragma once
// Internal to the pose evaluator (a detail, not model API): the work of a step cut into a few runs
// of items per thread, of about equal cost, by what each item cost in the last evaluation.
//
// Why not many small tasks shared out by TBB as threads come free: then the blocks a thread poses
// are seldom the patches whose normals it then works out, nor the ones it had the evaluation
// before. Measured on this project's two-core machines, every thread's share of the work took
// 15-20% longer than the same work on one thread alone (the data it needs is in the other core's
// cache). Runs cut by cost keep each thread on the same part of the mesh, step after step and
// pose after pose, and still end together: a pose moves a part of the face, and
// what moved last time is a good guess of what moves now (a slider drag, a clip's next frame).
// docs/performance.md has the figures.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <vector>

namespace mien::model::detail
{

// Where runs [bounds[i], bounds[i + 1]) of items [0, costs.size()) each cost about total / parts
// (bounds has parts + 1 entries, bounds[0] = 0 and bounds[parts] = the item count).
inline void splitByCost(const std::vector<float>& costs, int parts, std::vector<int>& bounds)
{
  assert(parts >= 1);
  double total = 0;
  for (const float c : costs)
  {
    total += c;
  }
  bounds.assign(static_cast<size_t>(parts) + 1, static_cast<int>(costs.size()));
  bounds[0] = 0;
  double sum = 0;
  int part = 1;
  for (size_t i = 0; i < costs.size() && part < parts; ++i)
  {
    sum += costs[i];
    while (part < parts && sum >= total * part / parts)
    {
      bounds[static_cast<size_t>(part++)] = static_cast<int>(i) + 1;
    }
  }
}

// Runs body(range) over [0, costs.size()) in runsPerThread runs per thread, split by cost
// (splitByCost); `bounds` is the caller's, to keep allocation out of the loop.
// A few runs a thread rather than one: a thread that is late (woken late, or descheduled on a
// loaded machine) leaves whole runs the others can take. Which thread takes which run is TBB's
// choice; on an idle machine its split of the range goes the same way every time, and one run a
// thread with a static partition measured the same (docs/performance.md).
inline constexpr int runsPerThread = 4;

template <typename Body>
void forEachRunByCost(const std::vector<float>& costs, std::vector<int>& bounds, const Body& body)
{
  const int parts =
    std::max(1, std::min(runsPerThread * tbb::this_task_arena::max_concurrency(), static_cast<int>(costs.size())));
  if (parts == 1)
  {
    body(tbb::blocked_range<int>(0, static_cast<int>(costs.size())));
    return;
  }
  splitByCost(costs, parts, bounds);
  tbb::parallel_for(
    tbb::blocked_range<int>(0, parts, 1),
    [&](const tbb::blocked_range<int>& runs) {
      for (int r = runs.begin(); r != runs.end(); ++r)
      {
        if (bounds[static_cast<size_t>(r)] < bounds[static_cast<size_t>(r) + 1])
        {
          body(tbb::blocked_range<int>(bounds[static_cast<size_t>(r)], bounds[static_cast<size_t>(r) + 1]));
        }
      }
    },
    tbb::simple_partitioner());
}

} // namespace mien::model::detail
