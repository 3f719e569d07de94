#include "render/DatasetRender.h"

#include "model/animation/DatasetSampler.h"
#include "model/base/AtomicFile.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/FaceScene.h"
#include "render/Lighting.h"
#include "render/OffscreenRenderer.h"
#include "render/PngQueue.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <deque>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

namespace mien::render
{
namespace
{

std::vector<CameraPreset> viewCameras(const DatasetSpec& spec)
{
  std::vector<CameraPreset> cameras;
  for (const std::string& view : spec.views)
  {
    cameras.push_back(*cameraPresetFromName(view));
  }
  return cameras;
}

std::vector<LightPreset> lightPresets(const DatasetSpec& spec)
{
  std::vector<LightPreset> lights;
  for (const std::string& light : spec.lights)
  {
    lights.push_back(*lightPresetFromName(light));
  }
  return lights;
}

// Which of the spec's lights item `item` gets: drawn from its own seed (a stream apart from the
// pose's), so the light does not depend on the shard either.
size_t lightOf(const DatasetSpec& spec, std::uint64_t item)
{
  return static_cast<size_t>(model::datasetItemSeed(spec.seed ^ 0x6C696768ULL, item) % spec.lights.size());
}

// The shard's manifest after an earlier run: the items still whole are kept (and the manifest
// rewritten with them alone, the header first); without one, a manifest of the header alone.
std::set<std::uint64_t> resume(const std::filesystem::path& folder, const DatasetSpec& spec, const Shard& shard)
{
  const std::filesystem::path path = folder / shardManifestName(shard);
  std::string text = datasetHeaderLine(spec, shard) + "\n";
  std::set<std::uint64_t> kept;
  std::error_code error;
  if (std::filesystem::exists(path, error))
  {
    const ShardManifest earlier = readDatasetManifest(path);
    if (!(earlier.spec == spec) || earlier.shard != shard)
    {
      throw std::runtime_error(path.string() +
                               ": holds another dataset (seed, count, sampler, size, views, lights, source or "
                               "version differ): use another folder, or remove it to start again");
    }
    for (const DatasetItem& item : earlier.items)
    {
      const bool whole = std::all_of(item.images.begin(), item.images.end(),
                                     [&](const DatasetImage& image) { return imageIsWhole(folder, image); });
      if (whole && kept.insert(item.item).second)
      {
        text += datasetItemLine(item, spec.mienVersion) + "\n";
      }
    }
  }
  model::writeFileAtomically(path, text);
  return kept;
}

// Items whose images are being written: each becomes a manifest line when all are on disk.
class PendingItems
{
public:
  PendingItems(const std::filesystem::path& manifest, const std::string& version)
    : out_(manifest, std::ios::binary | std::ios::app)
    , version_(version)
    , manifest_(manifest)
  {
    if (!out_)
    {
      throw std::runtime_error(manifest.string() + ": cannot append to the manifest");
    }
  }
  void add(DatasetItem item) { items_.push_back(std::move(item)); }
  // The files written so far, matched to their items in order; returns how many items completed.
  std::uint64_t written(const std::vector<WrittenPng>& files, const std::filesystem::path& folder)
  {
    for (const WrittenPng& file : files)
    {
      for (DatasetItem& item : items_)
      {
        for (DatasetImage& image : item.images)
        {
          if (image.bytes == 0 && folder / image.file == file.path)
          {
            image.bytes = file.bytes;
            image.crc32 = file.crc32;
          }
        }
      }
    }
    std::uint64_t completed = 0;
    while (!items_.empty() && std::all_of(items_.front().images.begin(), items_.front().images.end(),
                                          [](const DatasetImage& image) { return image.bytes > 0; }))
    {
      // One write of the whole line and its break, then flushed: a run stopped here leaves at
      // most a cut last line, which the next run drops (DatasetManifest.h).
      const std::string line = datasetItemLine(items_.front(), version_) + "\n";
      out_.write(line.data(), static_cast<std::streamsize>(line.size()));
      out_.flush();
      if (!out_)
      {
        throw std::runtime_error(manifest_.string() + ": cannot append to the manifest");
      }
      items_.pop_front();
      ++completed;
    }
    return completed;
  }

private:
  std::ofstream out_;
  std::string version_;
  std::filesystem::path manifest_;
  std::deque<DatasetItem> items_;
};

} // namespace

void checkDatasetSpec(const DatasetSpec& spec)
{
  if (!model::datasetSamplerFromName(spec.sampler))
  {
    throw std::invalid_argument("unknown sampler \"" + spec.sampler + "\" (known: library-mix, random)");
  }
  if (spec.views.empty() || spec.lights.empty())
  {
    throw std::invalid_argument("a dataset needs at least one view and one light");
  }
  std::set<std::string> seen;
  for (const std::string& view : spec.views)
  {
    if (!cameraPresetFromName(view))
    {
      throw std::invalid_argument("unknown view \"" + view + "\" (known: front, left, right, three-quarter, top)");
    }
    if (!seen.insert(view).second)
    {
      throw std::invalid_argument("view \"" + view + "\" is listed twice");
    }
  }
  for (const std::string& light : spec.lights)
  {
    if (!lightPresetFromName(light))
    {
      throw std::invalid_argument("unknown light \"" + light + "\" (known: " + lightPresetNames() + ")");
    }
  }
  if (spec.count == 0)
  {
    throw std::invalid_argument("a dataset needs at least one item (--count)");
  }
}

DatasetProgress renderDatasetShard(const model::Document& document, const DatasetSpec& spec, const Shard& shard,
                                   const DisplaySettings& display, const std::filesystem::path& folder,
                                   const DatasetProgressFunction& progress)
{
  checkDatasetSpec(spec);
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(folder / "images");
  const std::set<std::uint64_t> kept = resume(folder, spec, shard);

  DatasetProgress state;
  state.total = spec.count > shard.index ? (spec.count - shard.index + shard.count - 1) / shard.count : 0;
  state.kept = kept.size();
  state.done = kept.size();
  const auto report = [&] {
    state.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (progress)
    {
      progress(state);
    }
  };
  report();
  if (state.done == state.total)
  {
    return state;
  }

  const model::Face& face = document.face;
  const model::PrimitiveSet primitives = document.buildPrimitives();
  const model::DatasetSampler sampler = *model::datasetSamplerFromName(spec.sampler);
  OffscreenRenderer window(spec.width, spec.height);
  FaceScene scene(face);
  scene.setDisplay(display);
  scene.addTo(window.renderer());
  model::PoseEvaluator evaluator(face);
  model::PosedFace posed;

  // Each view's camera framed once, on the rest pose, so every item's images line up.
  const std::vector<CameraPreset> cameras = viewCameras(spec);
  const std::vector<LightPreset> lights = lightPresets(spec);
  evaluator.evaluate(primitives.defaults(), posed);
  scene.setPose(posed, primitives.defaults());
  std::vector<vtkSmartPointer<vtkCamera>> framed;
  for (const CameraPreset camera : cameras)
  {
    applyCameraPreset(window.renderer(), camera);
    framed.push_back(vtkSmartPointer<vtkCamera>::New());
    framed.back()->DeepCopy(window.renderer()->GetActiveCamera());
  }

  PngQueue writer;
  PendingItems pending(folder / shardManifestName(shard), spec.mienVersion);
  RgbImage frame;
  std::optional<size_t> lightShown;
  std::set<std::string> folders;
  for (std::uint64_t i = shard.index; i < spec.count; i += shard.count)
  {
    if (kept.count(i))
    {
      continue;
    }
    const model::PrimitiveValues values = model::datasetItemValues(sampler, spec.seed, i, document.library, primitives);
    evaluator.evaluate(values, posed);
    scene.setPose(posed, values);
    const size_t light = lightOf(spec, i);
    if (lightShown != light)
    {
      applyLightPreset(window.renderer(), lights[light]);
      lightShown = light;
    }
    DatasetItem item;
    item.item = i;
    item.light = spec.lights[light];
    for (int p = 0; p < primitives.size(); ++p)
    {
      item.values.emplace_back(primitives[p].name, values[static_cast<size_t>(p)]);
    }
    for (size_t v = 0; v < cameras.size(); ++v)
    {
      const std::string file = datasetImageFile(i, spec.views[v]);
      const std::filesystem::path path = folder / file;
      if (folders.insert(path.parent_path().string()).second)
      {
        std::filesystem::create_directories(path.parent_path());
      }
      item.images.push_back({spec.views[v], file, 0, 0});
      vtkCamera* active = window.renderer()->GetActiveCamera();
      active->DeepCopy(framed[v]);
      active->Modified(); // DeepCopy leaves the time stamp: the view matrices would stay cached
      window.renderer()->ResetCameraClippingRange();
      window.grab(frame);
      frame = writer.write(path, std::move(frame));
    }
    pending.add(std::move(item));
    state.done += pending.written(writer.takeWritten(), folder);
    report();
  }
  writer.finish();
  state.done += pending.written(writer.takeWritten(), folder);
  report();
  return state;
}

} // namespace mien::render
