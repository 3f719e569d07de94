#pragma once
// A dataset's manifests: JSON lines, one per shard (`manifest-shard-I-of-K.jsonl`), each a
// header line (what the dataset is: seed, count, sampler, size, views, lights, source, Mien's
// version, which shard) and then one line per item made (its primitive values, light, and each
// view's image with its size and CRC-32); `mien dataset merge` joins them into `manifest.jsonl`
// (the header without the shard, then every item in order) and `manifest.csv`. See docs/batch.md.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mien::render
{

struct DatasetSpec
{
  std::uint64_t seed = 1;
  std::uint64_t count = 0;
  std::string sampler = "library-mix";
  int width = 512;
  int height = 512;
  std::vector<std::string> views = {"front"};
  std::vector<std::string> lights = {"studio"};
  std::string source;      // the face's file as given, or "default face"
  std::string mienVersion; // of the run that made it

  bool operator==(const DatasetSpec&) const = default;
};

struct Shard
{
  std::uint64_t index = 0; // I
  std::uint64_t count = 1; // K: this shard makes the items i with i mod K == I

  bool has(std::uint64_t item) const { return item % count == index; }
  bool operator==(const Shard&) const = default;
};

struct DatasetImage
{
  std::string view;
  std::string file; // relative to the dataset's folder, with '/'
  std::uintmax_t bytes = 0;
  std::uint32_t crc32 = 0;

  bool operator==(const DatasetImage&) const = default;
};

struct DatasetItem
{
  std::uint64_t item = 0;
  std::string light;
  std::vector<std::pair<std::string, float>> values; // every primitive, in the rig's order
  std::vector<DatasetImage> images;                  // one per view, in the spec's order

  bool operator==(const DatasetItem&) const = default;
};

// "manifest-shard-I-of-K.jsonl".
std::string shardManifestName(const Shard& shard);
// Where item `item`'s image of `view` goes, relative to the folder: images in folders of 1000,
// so that no folder holds a million files ("images/0001/00001234-front.png").
std::string datasetImageFile(std::uint64_t item, const std::string& view);

// One line each (no line break), as written.
std::string datasetHeaderLine(const DatasetSpec& spec, const std::optional<Shard>& shard);
std::string datasetItemLine(const DatasetItem& item, const std::string& mienVersion);

// A manifest's contents as read: the header and the items of every whole, valid line. A last line
// that is cut short (a run stopped while writing it) is dropped and counted; any other bad line
// is an error naming the file and line.
struct ShardManifest
{
  DatasetSpec spec;
  std::optional<Shard> shard;
  std::vector<DatasetItem> items;
  bool lastLineCut = false;
};
ShardManifest readDatasetManifest(const std::filesystem::path& path);

// Whether the image is on disk whole: its size and CRC-32 as recorded.
bool imageIsWhole(const std::filesystem::path& folder, const DatasetImage& image);

// Joins the folder's shard manifests into manifest.jsonl and manifest.csv (atomically). Throws
// std::runtime_error naming what is wrong: shards of different datasets, items missing (listed,
// and which shards should have made them), items made twice, images missing or not whole.
struct MergeReport
{
  std::uint64_t items = 0;
  std::size_t shards = 0;
};
MergeReport mergeDataset(const std::filesystem::path& folder);

} // namespace mien::render
