// mien_python_bench: what evaluating a pose through `import mien` costs over the C++ call it
// makes, on the default face at about 100k vertices (issue goal: within 10%). One process: the
// benchmark embeds Python, imports the built module, and times the same evaluation both ways,
// alternating, so that the machine's load falls on both alike.
//   BM_EvaluateThroughPython   face.evaluate(values, into=pose) called from Python code
//   BM_EvaluateInCpp           PoseEvaluator::evaluate on the same face and values
// `ratio` (on the Python one) = Python's time per call / C++'s, from the same iterations.

#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"

#include <benchmark/benchmark.h>
#include <pybind11/embed.h>

#include <chrono>

namespace py = pybind11;

namespace
{

using namespace mien;
using clock_type = std::chrono::steady_clock;

constexpr int triangles = 200'000; // about 100k vertices

void BM_EvaluateThroughPython(benchmark::State& state)
{
  py::scoped_interpreter python;
  py::module_::import("sys").attr("path").attr("insert")(0, MIEN_PYTHON_MODULE_DIR);
  py::dict scope;
  py::exec(R"(
import mien
face = mien.default_face(triangles=)" +
             std::to_string(triangles) + R"()
values = face.expression("Happiness")
pose = face.evaluate(values)
def step():
    face.evaluate(values, into=pose)
)",
           scope);
  const py::object step = scope["step"];
  const int vertices = scope["face"].attr("vertex_count").cast<int>();

  model::HeadParameters parameters;
  parameters.triangles = triangles;
  const model::Document doc = model::defaultDocument(parameters);
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  const model::PrimitiveValues values = model::toValues(*doc.library.find("Happiness"), primitives);
  model::PoseEvaluator evaluator(doc.face);
  model::PosedFace posed;
  evaluator.evaluate(values, posed);

  double pythonSeconds = 0;
  double cppSeconds = 0;
  for (auto _ : state)
  {
    auto start = clock_type::now();
    step();
    pythonSeconds += std::chrono::duration<double>(clock_type::now() - start).count();
    state.PauseTiming();
    start = clock_type::now();
    evaluator.evaluate(values, posed);
    benchmark::DoNotOptimize(posed.positions.data());
    cppSeconds += std::chrono::duration<double>(clock_type::now() - start).count();
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["vertices"] = vertices;
  state.counters["python_ms"] = 1e3 * pythonSeconds / n;
  state.counters["cpp_ms"] = 1e3 * cppSeconds / n;
  state.counters["ratio"] = pythonSeconds / cppSeconds;
}

} // namespace

BENCHMARK(BM_EvaluateThroughPython)->Unit(benchmark::kMillisecond)->MinTime(3.0);
BENCHMARK_MAIN();
