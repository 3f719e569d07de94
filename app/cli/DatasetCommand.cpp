// `mien dataset`: a labelled synthetic dataset (images and the primitive values that made them),
// one shard of it per process so it splits over job-array engines (Slurm arrays, Kubernetes
// Indexed Jobs, GNU parallel) with no scheduler of ours; `mien dataset merge DIR` joins the
// shards' manifests and checks that the dataset is complete. See docs/batch.md.

#include "cli/Commands.h"

#include "cli/ImageSize.h"
#include "cli/InputOptions.h"
#include "model/base/Version.h"
#include "render/DatasetRender.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <unistd.h>

namespace mien::cli
{
namespace
{

struct DatasetOptions
{
  InputOptions input;
  std::string output;
  std::uint64_t count = 0;
  std::uint64_t seed = 1;
  std::string sampler = "library-mix";
  std::vector<std::string> views = {"front"};
  std::vector<std::string> lights = {"studio"};
  std::string size = "512x512";
  std::string shard = "0/1";
  std::uint64_t shardCount = 0; // for --shard auto under engines that give an index only
  std::string progress = "bar";
  std::string mergeFolder;
};

std::uint64_t parseCount(const std::string& text, const std::string& what)
{
  std::uint64_t value = 0;
  std::istringstream in(text);
  if (text.empty() || text[0] == '-' || !(in >> value) || !in.eof())
  {
    throw std::runtime_error(what + ": expected a non-negative integer, got \"" + text + "\"");
  }
  return value;
}

const char* environment(const char* name)
{
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0' ? value : nullptr;
}

// --shard I/K, or auto: Slurm's array variables (the task's place in the array, whatever index
// the array starts at), Kubernetes' JOB_COMPLETION_INDEX or GNU parallel's PARALLEL_SEQ (1-based)
// with the count from --shard-count or MIEN_SHARD_COUNT.
render::Shard parseShard(const DatasetOptions& options)
{
  render::Shard shard;
  if (options.shard != "auto")
  {
    const size_t slash = options.shard.find('/');
    if (slash == std::string::npos)
    {
      throw std::runtime_error("--shard expects I/K (0 <= I < K) or auto, got \"" + options.shard + "\"");
    }
    shard.index = parseCount(options.shard.substr(0, slash), "--shard's I");
    shard.count = parseCount(options.shard.substr(slash + 1), "--shard's K");
  }
  else if (const char* task = environment("SLURM_ARRAY_TASK_ID"))
  {
    const char* count = environment("SLURM_ARRAY_TASK_COUNT");
    if (count == nullptr)
    {
      throw std::runtime_error("--shard auto: SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
    }
    const char* min = environment("SLURM_ARRAY_TASK_MIN");
    const std::uint64_t first = min ? parseCount(min, "SLURM_ARRAY_TASK_MIN") : 0;
    const std::uint64_t id = parseCount(task, "SLURM_ARRAY_TASK_ID");
    if (id < first)
    {
      throw std::runtime_error("--shard auto: SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
    }
    shard.index = id - first; // an array of consecutive indices (--array=A-B), as docs/batch.md runs it
    shard.count = parseCount(count, "SLURM_ARRAY_TASK_COUNT");
  }
  else
  {
    const char* index = environment("JOB_COMPLETION_INDEX");
    const char* seq = environment("PARALLEL_SEQ");
    if (index == nullptr && seq == nullptr)
    {
      throw std::runtime_error("--shard auto: none of SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX or PARALLEL_SEQ "
                               "is set (see docs/batch.md)");
    }
    std::uint64_t count = options.shardCount;
    if (count == 0)
    {
      const char* fromEnvironment = environment("MIEN_SHARD_COUNT");
      if (fromEnvironment == nullptr)
      {
        throw std::runtime_error(std::string("--shard auto with ") + (index ? "JOB_COMPLETION_INDEX" : "PARALLEL_SEQ") +
                                 " needs the number of shards: --shard-count K or MIEN_SHARD_COUNT");
      }
      count = parseCount(fromEnvironment, "MIEN_SHARD_COUNT");
    }
    shard.count = count;
    if (index)
    {
      shard.index = parseCount(index, "JOB_COMPLETION_INDEX");
    }
    else
    {
      const std::uint64_t sequence = parseCount(seq, "PARALLEL_SEQ");
      if (sequence == 0)
      {
        throw std::runtime_error("--shard auto: PARALLEL_SEQ starts at 1, got 0");
      }
      shard.index = sequence - 1;
    }
  }
  if (shard.count == 0 || shard.count > 1'000'000 || shard.index >= shard.count)
  {
    throw std::runtime_error("--shard: expected 0 <= I < K <= 1000000, got " + std::to_string(shard.index) + "/" +
                             std::to_string(shard.count));
  }
  return shard;
}

std::string duration(double seconds)
{
  const long long s = std::llround(seconds);
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%lldh %02lldm", s / 3600, s / 60 % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%lldm %02llds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%llds", s);
  return text;
}

// The rate counts only the items made in this run (kept ones cost nothing).
void showProgress(const render::DatasetProgress& p, const std::string& mode, const render::Shard& shard)
{
  const std::uint64_t made = p.done - p.kept;
  const double rate = p.seconds > 0 ? static_cast<double>(made) / p.seconds : 0;
  const double left = rate > 0 ? static_cast<double>(p.total - p.done) / rate : -1;
  if (mode == "json")
  {
    std::printf("{\"shard\":[%llu,%llu],\"done\":%llu,\"total\":%llu,\"kept\":%llu,\"items_per_second\":%.3f,"
                "\"seconds\":%.3f,\"seconds_left\":%s}\n",
                static_cast<unsigned long long>(shard.index), static_cast<unsigned long long>(shard.count),
                static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(p.total),
                static_cast<unsigned long long>(p.kept), rate, p.seconds,
                left < 0 ? "null" : std::to_string(std::lround(left)).c_str());
    std::fflush(stdout);
    return;
  }
  if (mode != "bar" || !::isatty(2))
  {
    return;
  }
  constexpr int width = 30;
  const int filled = p.total == 0 ? width : static_cast<int>(p.done * width / p.total);
  std::fprintf(stderr, "\rdataset [%s%s] %llu/%llu items  %.1f/s  %s left   ",
               std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(width - filled), '.').c_str(), static_cast<unsigned long long>(p.done),
               static_cast<unsigned long long>(p.total), rate, left < 0 ? "?" : duration(left).c_str());
  if (p.done == p.total)
  {
    std::fputc('\n', stderr);
  }
}

int runDataset(const DatasetOptions& options)
{
  if (options.output.empty())
  {
    throw std::runtime_error("dataset: -o DIR is required (the folder the images and manifest go to)");
  }
  if (options.count == 0)
  {
    throw std::runtime_error("dataset: --count N is required (the items in the whole dataset, N >= 1)");
  }
  if (options.progress != "bar" && options.progress != "json" && options.progress != "none")
  {
    throw std::runtime_error("--progress expects bar, json or none, got \"" + options.progress + "\"");
  }
  render::DatasetSpec spec;
  spec.count = options.count;
  spec.seed = options.seed;
  spec.sampler = options.sampler;
  spec.views = options.views;
  spec.lights = options.lights;
  std::tie(spec.width, spec.height) = parseImageSize(options.size);
  spec.source = options.input.file.empty() ? "default face" : options.input.file;
  spec.mienVersion = version();
  try
  {
    render::checkDatasetSpec(spec);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(std::string("dataset: ") + e.what());
  }
  const render::Shard shard = parseShard(options);
  const model::LoadedProject loaded = options.input.load();
  const render::DatasetProgress done =
    render::renderDatasetShard(loaded.document, spec, shard, render::DisplaySettings{}, options.output,
                               [&](const render::DatasetProgress& p) { showProgress(p, options.progress, shard); });
  if (options.progress != "json")
  {
    std::cerr << "dataset: shard " << shard.index << "/" << shard.count << ": " << done.done << " items in "
              << options.output << " (" << done.kept << " kept from an earlier run)\n";
  }
  return 0;
}

int runMerge(const std::string& folder)
{
  const render::MergeReport report = render::mergeDataset(folder);
  std::cout << folder << ": " << report.items << " items from " << report.shards
            << " shard manifests; wrote manifest.jsonl and manifest.csv\n";
  return 0;
}

} // namespace

Runner addDatasetCommand(CLI::App& app)
{
  auto options = std::make_shared<DatasetOptions>();
  CLI::App* command = app.add_subcommand(
    "dataset", "Render a labelled dataset (images and the primitive values that made them), "
               "one shard per process; `mien dataset merge DIR` joins the shards (needs an X server)");
  options->input.addTo(*command);
  command->add_option("-o,--output", options->output, "The dataset's folder (images/, the shard's manifest)");
  command->add_option("--count,-n", options->count, "Items in the whole dataset (all shards); required");
  command->add_option("--seed,-s", options->seed, "Item i is a function of the seed and i alone")
    ->capture_default_str();
  command->add_option("--sampler", options->sampler, "library-mix (the random mode's mixes) or random")
    ->capture_default_str();
  command->add_option("--views", options->views, "Cameras, each item from all: front, left, right, three-quarter, top")
    ->delimiter(',')
    ->capture_default_str();
  command->add_option("--lights", options->lights, "Lights, one drawn per item: studio, left, right, top, soft")
    ->delimiter(',')
    ->capture_default_str();
  command->add_option("--size", options->size, "Image size, WIDTHxHEIGHT")->capture_default_str();
  command
    ->add_option("--shard", options->shard,
                 "I/K: make the items i with i mod K == I; auto: from SLURM_ARRAY_TASK_ID/COUNT, "
                 "JOB_COMPLETION_INDEX or PARALLEL_SEQ")
    ->capture_default_str();
  command->add_option("--shard-count", options->shardCount,
                      "With --shard auto under Kubernetes or GNU parallel: the number of shards (or MIEN_SHARD_COUNT)");
  command->add_option("--progress", options->progress, "bar (on a terminal), json (lines on stdout) or none")
    ->capture_default_str();
  CLI::App* merge = command->add_subcommand("merge", "Join a dataset's shard manifests and check it is complete");
  merge->add_option("DIR", options->mergeFolder, "The dataset's folder")->required();
  // `merge` takes none of the dataset's own options.
  command->require_subcommand(0, 1);
  return [command, merge, options]() {
    if (merge->parsed())
    {
      return runMerge(options->mergeFolder);
    }
    return command->parsed() ? runDataset(*options) : -1;
  };
}

} // namespace mien::cli
