// Rig transfer and conform, as `mien rig` and `mien conform` run them (issue 15's goals: rig
// ICT-FaceKit's head under 5 s, conform the default head to a 100k-vertex scan under 20 s).
// Counters: the goal in seconds and the vertex counts. The ICT run needs ../shared/data beside
// the checkout (it is skipped without it); the scan is one we make ourselves.
//
//   build/bench/mien_bench --benchmark_filter='RigTransfer|Conform' --benchmark_repetitions=3

#include "model/formats/ObjFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/HeadGenerator.h"
#include "model/generator/KnownTopologies.h"
#include "model/transfer/Conform.h"
#include "model/transfer/RigTransfer.h"

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <filesystem>

namespace
{

using namespace mien::model;

void BM_RigTransferIct(benchmark::State& state)
{
  const std::filesystem::path file =
    std::filesystem::path(MIEN_SHARED_DATA) / "ict-facekit" / "generic_neutral_mesh.obj";
  if (!std::filesystem::exists(file))
  {
    state.SkipWithError("ICT-FaceKit's head is not beside the checkout (../shared/data)");
    return;
  }
  // What `mien rig` does after reading the file: the default face, the topology recognised.
  const Face target = meshOnlyFace(readObj(file));
  const Document source = defaultDocument();
  for (auto _ : state)
  {
    const auto known = recogniseTopology(target.mesh);
    Face rigged = transferRig(source.face, target, known->landmarks, transferOptionsFor(*known));
    benchmark::DoNotOptimize(rigged);
  }
  state.counters["goal_s"] = 5;
  state.counters["vertices"] = target.mesh.vertexCount();
}
BENCHMARK(BM_RigTransferIct)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_ConformScan(benchmark::State& state)
{
  // Another person's head at scanner density, turned, scaled to centimetres and moved: its own
  // landmarks are the ones a tracker would give.
  HeadParameters person{.faceWidth = 1.15f, .chinLength = 1.1f, .noseLength = 0.85f};
  person.triangles = static_cast<int>(state.range(0));
  Face scan = generateHead(person);
  const Eigen::Matrix3f r = Eigen::AngleAxisf(0.35f, Eigen::Vector3f(0.2f, 1.0f, 0.1f).normalized()).toRotationMatrix();
  Eigen::Matrix3Xf x = scan.mesh.restPositions();
  for (Eigen::Index v = 0; v < x.cols(); ++v)
  {
    x.col(v) = 0.1f * (r * x.col(v)) + Eigen::Vector3f(4.0f, -12.0f, 30.0f);
  }
  scan.mesh = TriangleMesh(std::move(x), scan.mesh.triangles());
  const Document head = defaultDocument();
  for (auto _ : state)
  {
    Face out = conformHead(head.face, scan.landmarks, &scan);
    benchmark::DoNotOptimize(out);
  }
  state.counters["goal_s"] = 20;
  state.counters["scan_vertices"] = scan.mesh.vertexCount();
}
BENCHMARK(BM_ConformScan)->Arg(200000)->Unit(benchmark::kMillisecond)->Iterations(2);

} // namespace
