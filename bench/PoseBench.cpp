// mien_bench: full pose evaluation (every primitive active, normals included) on synthetic heads
// of ~1k to ~1M vertices with 18 and 40 muscles, against the floor of copying the same position
// and normal arrays. Reports vertices, muscles and ns_per_vertex_muscle (time / V / M).
// BM_Speedup runs the fast path and the plain reference loop on the same mesh, interleaved in
// one process, and reports their ratio (`speedup`): Waters' 18 linear muscles (mixed:0) and the
// same rig with sphincters and a sheet among them (mixed:1, 22 muscles, each counted once).
//
//   build/bench/mien_bench                       # all cases
//   build/bench/mien_bench --benchmark_filter=100000/18
//   build/bench/mien_bench --benchmark_filter=Speedup --benchmark_repetitions=3
//   build/bench/mien_bench --benchmark_format=json

#include "model/generator/HeadGenerator.h"
#include "model/pose/PoseEvaluator.h"
#include "support/SyntheticFace.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <tuple>
#include <utility>

namespace
{

using namespace mien;
using namespace mien::model;

// Faces are expensive to build at 1M vertices: build each once. `mixed` adds the sphincters and
// the sheet of SyntheticFaceOptions::mixedKinds among the linear muscles.
const Face& faceFor(int vertices, int muscles, bool mixed = false)
{
  static std::map<std::tuple<int, int, bool>, std::unique_ptr<Face>> cache;
  auto& slot = cache[{vertices, muscles, mixed}];
  if (!slot)
  {
    testing::SyntheticFaceOptions options;
    options.targetVertices = vertices;
    options.musclePairs = muscles / 2;
    options.mixedKinds = mixed;
    slot = std::make_unique<Face>(testing::makeSyntheticFace(options));
  }
  return *slot;
}

// Every primitive away from its default (the same pose for every case): muscles contracted, jaw open, lids half closed, eyes and
// head turned.
PrimitiveValues activePose(const Face& face)
{
  const PrimitiveSet set(face.rig);
  PrimitiveValues values(static_cast<size_t>(set.size()));
  for (int i = 0; i < set.size(); ++i)
  {
    values[static_cast<size_t>(i)] =
      set[i].kind == PrimitiveKind::Muscle ? 0.8f + 0.02f * static_cast<float>(i % 10) : 7.0f;
  }
  return values;
}

// Runs `step` for every iteration and reports the counters. ns_per_vertex_muscle is the wall
// time of the loop divided by iterations, vertices and muscles, in nanoseconds.
template <typename Step>
void measure(benchmark::State& state, const Face& face, Step step)
{
  step(); // first touch of the output arrays outside the timing
  const auto start = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    step();
    benchmark::ClobberMemory();
  }
  const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
  const double v = face.mesh.vertexCount();
  const double m = static_cast<double>(face.rig.muscles.size());
  state.counters["vertices"] = v;
  state.counters["muscles"] = m;
  state.counters["ns_per_vertex_muscle"] = ns / (static_cast<double>(state.iterations()) * v * m);
}

// The fast evaluator on `face`, every primitive active.
void measureEvaluation(benchmark::State& state, const Face& face)
{
  const PrimitiveValues values = activePose(face);
  PoseEvaluator evaluator(face);
  PosedFace posed;
  measure(state, face, [&] {
    evaluator.evaluate(values, posed);
    benchmark::DoNotOptimize(posed.positions.data());
  });
}

void BM_PoseEvaluate(benchmark::State& state)
{
  measureEvaluation(state, faceFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
}

void BM_PoseReference(benchmark::State& state)
{
  const Face& face = faceFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  const PrimitiveValues values = activePose(face);
  PosedFace posed;
  measure(state, face, [&] {
    PoseEvaluator::evaluateReference(face, values, posed);
    benchmark::DoNotOptimize(posed.positions.data());
  });
}

// The floor: copying rest positions and normals into the output arrays, nothing else.
void BM_CopyFloor(benchmark::State& state)
{
  const Face& face = faceFor(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Eigen::Matrix3Xf positions(3, face.mesh.vertexCount());
  Eigen::Matrix3Xf normals(3, face.mesh.vertexCount());
  measure(state, face, [&] {
    positions = face.mesh.restPositions();
    normals = face.mesh.restNormals();
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
  });
}

// The fast path against the reference loop in the same process, interleaved: each iteration
// times one reference evaluation and then `fastRuns` fast ones, so both see the same machine
// (its load drifts). The benchmark's time is the fast path's; `speedup` is the reference's mean
// time over the fast path's, `ns_per_vertex_muscle` and `reference_ns_per_vertex_muscle` each
// time over vertices and muscles (every muscle counted once, whatever its kind).
void BM_Speedup(benchmark::State& state)
{
  const Face& face = faceFor(static_cast<int>(state.range(0)), 18, state.range(1) != 0);
  const PrimitiveValues values = activePose(face);
  PoseEvaluator evaluator(face);
  PosedFace fast;
  PosedFace reference;
  evaluator.evaluate(values, fast); // first touch outside the timing
  PoseEvaluator::evaluateReference(face, values, reference);
  constexpr int fastRuns = 8;
  using Clock = std::chrono::steady_clock;
  double referenceNs = 0.0;
  double fastNs = 0.0;
  long fastCount = 0;
  for (auto _ : state)
  {
    const auto t0 = Clock::now();
    PoseEvaluator::evaluateReference(face, values, reference);
    benchmark::DoNotOptimize(reference.positions.data());
    benchmark::ClobberMemory();
    const auto t1 = Clock::now();
    for (int i = 0; i < fastRuns; ++i)
    {
      evaluator.evaluate(values, fast);
      benchmark::DoNotOptimize(fast.positions.data());
      benchmark::ClobberMemory();
    }
    const auto t2 = Clock::now();
    const double ref = std::chrono::duration<double, std::nano>(t1 - t0).count();
    const double fst = std::chrono::duration<double, std::nano>(t2 - t1).count();
    referenceNs += ref;
    fastNs += fst;
    fastCount += fastRuns;
    state.SetIterationTime(fst / fastRuns * 1e-9);
  }
  const double v = face.mesh.vertexCount();
  const double m = static_cast<double>(face.rig.muscles.size());
  const double referenceMean = referenceNs / static_cast<double>(state.iterations());
  const double fastMean = fastNs / static_cast<double>(fastCount);
  state.counters["vertices"] = v;
  state.counters["muscles"] = m;
  state.counters["ns_per_vertex_muscle"] = fastMean / (v * m);
  state.counters["reference_ns_per_vertex_muscle"] = referenceMean / (v * m);
  state.counters["speedup"] = referenceMean / fastMean;
}

void sizes(benchmark::internal::Benchmark* b)
{
  for (const int muscles : {18, 40})
  {
    for (const int vertices : {1000, 10000, 100000, 1000000})
    {
      b->Args({vertices, muscles});
    }
  }
  b->ArgNames({"vertices", "muscles"})->Unit(benchmark::kMicrosecond)->UseRealTime();
}

} // namespace

// The default head at about 20k, 200k and 1M skin triangles' worth of vertices, its 38 muscles
// all contracted (so all its wrinkles are driven), with its wrinkles (wrinkles:1) and without (0):
// what the wrinkles cost, as a ratio of one run.
void BM_DefaultFaceEvaluate(benchmark::State& state)
{
  static std::map<std::pair<int, bool>, std::unique_ptr<Face>> cache;
  const bool wrinkles = state.range(1) != 0;
  auto& slot = cache[{static_cast<int>(state.range(0)), wrinkles}];
  if (!slot)
  {
    slot = std::make_unique<Face>(generateHead({.triangles = 2 * static_cast<int>(state.range(0))}));
    if (!wrinkles)
    {
      slot->rig.wrinkles.clear();
    }
  }
  measureEvaluation(state, *slot);
}

BENCHMARK(BM_PoseEvaluate)->Apply(sizes);
BENCHMARK(BM_DefaultFaceEvaluate)
  ->ArgNames({"vertices", "wrinkles"})
  ->ArgsProduct({{20000, 200000, 1000000}, {0, 1}})
  ->Unit(benchmark::kMicrosecond)
  ->UseRealTime();
BENCHMARK(BM_PoseReference)->Apply(sizes);
BENCHMARK(BM_CopyFloor)->Apply(sizes);
BENCHMARK(BM_Speedup)
  ->ArgNames({"vertices", "mixed"})
  ->ArgsProduct({{100000, 1000000}, {0, 1}})
  ->Unit(benchmark::kMicrosecond)
  ->UseManualTime();
BENCHMARK_MAIN();
