#pragma once
// `mien dataset`: a shard of a synthetic dataset rendered into a folder: each item's pose
// (model/animation/DatasetSampler.h: a function of the seed and the item alone), rendered from
// every view under one light drawn for it, written as PNGs, and recorded in the shard's
// manifest (DatasetManifest.h) as soon as its images are on disk. A rerun of a shard keeps the
// items already whole (their images' sizes and CRCs as recorded) and makes the rest, so a
// pre-empted array job is simply resubmitted. In the library so the benchmark measures exactly
// what a user runs (bench/RenderBench.cpp).

#include "model/document/Document.h"
#include "render/DatasetManifest.h"
#include "render/DisplaySettings.h"

#include <chrono>
#include <filesystem>
#include <functional>

namespace mien::render
{

struct DatasetProgress
{
  std::uint64_t done = 0;  // items of this shard finished, kept ones included
  std::uint64_t total = 0; // items of this shard
  std::uint64_t kept = 0;  // whole from an earlier run, not made again
  double seconds = 0;      // since the shard started
};
using DatasetProgressFunction = std::function<void(const DatasetProgress&)>;

// Checks the spec's sampler, views (camera presets) and lights (light presets); throws
// std::invalid_argument naming the one that is not known and listing the known ones.
void checkDatasetSpec(const DatasetSpec& spec);

// Renders shard `shard` of the dataset into `folder` (created when missing). Throws
// std::runtime_error (or FileFormatError, for a manifest that cannot be read) naming the file:
// the folder holding another dataset's shard of the same name is refused, not overwritten.
DatasetProgress renderDatasetShard(const model::Document& document, const DatasetSpec& spec, const Shard& shard,
                                   const DisplaySettings& display, const std::filesystem::path& folder,
                                   const DatasetProgressFunction& progress = {});

} // namespace mien::render
