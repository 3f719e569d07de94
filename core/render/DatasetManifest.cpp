#include "render/DatasetManifest.h"

#include "render/PngWriter.h"

#include "model/base/AtomicFile.h"
#include "model/base/JsonReader.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace mien::render
{
namespace
{

using Json = nlohmann::ordered_json;
using model::childPath;
using model::FileFormatError;
using model::JsonReader;
namespace limits = model::limits;

constexpr int formatVersion = 1;
constexpr std::uint64_t maxItems = 1'000'000'000;

std::string hex32(std::uint32_t value)
{
  char text[9];
  std::snprintf(text, sizeof text, "%08x", value);
  return text;
}

std::string oneLine(const Json& value)
{
  return value.dump(-1, ' ', false, Json::error_handler_t::strict);
}

Json specJson(const DatasetSpec& spec)
{
  Json j;
  j["mien_dataset"] = formatVersion;
  j["seed"] = spec.seed;
  j["count"] = spec.count;
  j["sampler"] = spec.sampler;
  j["size"] = {spec.width, spec.height};
  j["views"] = spec.views;
  j["lights"] = spec.lights;
  j["source"] = spec.source;
  j["mien"] = spec.mienVersion;
  return j;
}

std::vector<std::string> names(const JsonReader& r, const Json& value, const std::string& path)
{
  std::vector<std::string> out;
  const Json& list = r.array(value, path, 64);
  for (size_t i = 0; i < list.size(); ++i)
  {
    out.push_back(r.name(list[i], childPath(path, i)));
  }
  if (out.empty())
  {
    r.fail(path, "expected at least one name");
  }
  return out;
}

void readSpec(const JsonReader& r, const Json& j, ShardManifest& m)
{
  r.object(j, "", {"mien_dataset", "seed", "count", "sampler", "size", "views", "lights", "source", "mien", "shard"});
  r.integer(r.member(j, "", "mien_dataset"), "/mien_dataset", formatVersion, formatVersion);
  const Json& seed = r.member(j, "", "seed");
  if (!seed.is_number_unsigned())
  {
    r.expected("/seed", "an unsigned 64-bit integer", seed);
  }
  m.spec.seed = seed.get<std::uint64_t>();
  m.spec.count = static_cast<std::uint64_t>(r.integer(r.member(j, "", "count"), "/count", 1, maxItems));
  m.spec.sampler = r.name(r.member(j, "", "sampler"), "/sampler");
  const Json& size = r.array(r.member(j, "", "size"), "/size", 2);
  if (size.size() != 2)
  {
    r.expected("/size", "[width, height]", size);
  }
  m.spec.width = static_cast<int>(r.integer(size[0], "/size/0", 1, 16384));
  m.spec.height = static_cast<int>(r.integer(size[1], "/size/1", 1, 16384));
  m.spec.views = names(r, r.member(j, "", "views"), "/views");
  m.spec.lights = names(r, r.member(j, "", "lights"), "/lights");
  m.spec.source = r.string(r.member(j, "", "source"), "/source", limits::maxStringBytes);
  m.spec.mienVersion = r.name(r.member(j, "", "mien"), "/mien");
  if (const Json* shard = r.optionalMember(j, "shard"))
  {
    const Json& pair = r.array(*shard, "/shard", 2);
    if (pair.size() != 2)
    {
      r.expected("/shard", "[index, count]", pair);
    }
    Shard s;
    s.count = static_cast<std::uint64_t>(r.integer(pair[1], "/shard/1", 1, 1'000'000));
    s.index = static_cast<std::uint64_t>(r.integer(pair[0], "/shard/0", 0, static_cast<long long>(s.count) - 1));
    m.shard = s;
  }
}

DatasetItem readItem(const JsonReader& r, const Json& j, const DatasetSpec& spec)
{
  r.object(j, "", {"item", "light", "values", "images", "mien"});
  DatasetItem item;
  item.item =
    static_cast<std::uint64_t>(r.integer(r.member(j, "", "item"), "/item", 0, static_cast<long long>(spec.count) - 1));
  item.light = r.name(r.member(j, "", "light"), "/light");
  if (std::find(spec.lights.begin(), spec.lights.end(), item.light) == spec.lights.end())
  {
    r.fail("/light", "\"" + item.light + "\" is not one of the header's lights");
  }
  const Json& values = r.member(j, "", "values");
  if (!values.is_object() || values.size() > 4096)
  {
    r.expected("/values", "an object of primitive values", values);
  }
  for (const auto& [name, value] : values.items())
  {
    item.values.emplace_back(name, r.floatNumber(value, childPath("/values", name)));
  }
  const Json& images = r.array(r.member(j, "", "images"), "/images", spec.views.size());
  if (images.size() != spec.views.size())
  {
    r.fail("/images", "expected one image per view (" + std::to_string(spec.views.size()) + "), got " +
                        std::to_string(images.size()));
  }
  for (size_t v = 0; v < images.size(); ++v)
  {
    const std::string path = childPath("/images", v);
    r.object(images[v], path, {"view", "file", "bytes", "crc32"});
    DatasetImage image;
    image.view = r.name(r.member(images[v], path, "view"), path + "/view");
    if (image.view != spec.views[v])
    {
      r.fail(path + "/view", "expected \"" + spec.views[v] + "\" (the header's views, in order)");
    }
    image.file = r.string(r.member(images[v], path, "file"), path + "/file", limits::maxStringBytes);
    if (image.file != datasetImageFile(item.item, image.view))
    {
      r.fail(path + "/file", "expected \"" + datasetImageFile(item.item, image.view) + "\"");
    }
    image.bytes = static_cast<std::uintmax_t>(
      r.integer(r.member(images[v], path, "bytes"), path + "/bytes", 1, static_cast<long long>(limits::maxFileBytes)));
    const std::string crc = r.string(r.member(images[v], path, "crc32"), path + "/crc32", 8);
    const auto [end, error] = std::from_chars(crc.data(), crc.data() + crc.size(), image.crc32, 16);
    if (crc.size() != 8 || error != std::errc() || end != crc.data() + crc.size())
    {
      r.fail(path + "/crc32", "expected 8 hexadecimal digits, got \"" + crc + "\"");
    }
    item.images.push_back(std::move(image));
  }
  return item;
}

std::string csvField(const std::string& text)
{
  if (text.find_first_of(",\"\n") == std::string::npos)
  {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text)
  {
    quoted += c == '"' ? "\"\"" : std::string(1, c);
  }
  return quoted + "\"";
}

std::string floatText(float value)
{
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  return std::string(buffer, end);
}

std::string csvOf(const DatasetSpec& spec, const std::vector<DatasetItem>& items)
{
  std::ostringstream out;
  out << "item,light";
  for (const std::string& view : spec.views)
  {
    out << ',' << csvField("image_" + view);
  }
  if (!items.empty())
  {
    for (const auto& [name, value] : items.front().values)
    {
      out << ',' << csvField(name);
    }
  }
  out << '\n';
  for (const DatasetItem& item : items)
  {
    out << item.item << ',' << csvField(item.light);
    for (const DatasetImage& image : item.images)
    {
      out << ',' << csvField(image.file);
    }
    for (const auto& [name, value] : item.values)
    {
      out << ',' << floatText(value);
    }
    out << '\n';
  }
  return out.str();
}

} // namespace

std::string shardManifestName(const Shard& shard)
{
  return "manifest-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl";
}

std::string datasetImageFile(std::uint64_t item, const std::string& view)
{
  char folder[32];
  char file[32];
  std::snprintf(folder, sizeof folder, "%04llu", static_cast<unsigned long long>(item / 1000));
  std::snprintf(file, sizeof file, "%08llu", static_cast<unsigned long long>(item));
  return "images/" + std::string(folder) + "/" + file + "-" + view + ".png";
}

std::string datasetHeaderLine(const DatasetSpec& spec, const std::optional<Shard>& shard)
{
  Json j = specJson(spec);
  if (shard)
  {
    j["shard"] = {shard->index, shard->count};
  }
  return oneLine(j);
}

std::string datasetItemLine(const DatasetItem& item, const std::string& mienVersion)
{
  Json j;
  j["item"] = item.item;
  j["light"] = item.light;
  Json values = Json::object();
  for (const auto& [name, value] : item.values)
  {
    values[name] = model::jsonFloat(value);
  }
  j["values"] = std::move(values);
  Json images = Json::array();
  for (const DatasetImage& image : item.images)
  {
    images.push_back(
      {{"view", image.view}, {"file", image.file}, {"bytes", image.bytes}, {"crc32", hex32(image.crc32)}});
  }
  j["images"] = std::move(images);
  j["mien"] = mienVersion;
  return oneLine(j);
}

ShardManifest readDatasetManifest(const std::filesystem::path& path)
{
  const std::string text = model::readInputFile(path, limits::maxFileBytes);
  ShardManifest m;
  size_t line = 0;
  for (size_t start = 0; start < text.size();)
  {
    const size_t end = text.find('\n', start);
    const bool complete = end != std::string::npos;
    const std::string lineText = text.substr(start, complete ? end - start : std::string::npos);
    start = complete ? end + 1 : text.size();
    ++line;
    const std::string where = path.string() + ":" + std::to_string(line);
    if (!complete && line > 1)
    {
      m.lastLineCut = true; // every line is written whole with its line break: this one was cut
      break;
    }
    const Json j = model::parseJsonText(lineText, where);
    const JsonReader reader(where);
    if (line == 1)
    {
      readSpec(reader, j, m);
      continue;
    }
    m.items.push_back(readItem(reader, j, m.spec));
    if (m.shard && !m.shard->has(m.items.back().item))
    {
      reader.fail("/item", std::to_string(m.items.back().item) + " is not shard " + std::to_string(m.shard->index) +
                             " of " + std::to_string(m.shard->count) + "'s");
    }
  }
  if (line == 0)
  {
    throw FileFormatError(path.string() + ": empty: expected a dataset manifest header");
  }
  return m;
}

bool imageIsWhole(const std::filesystem::path& folder, const DatasetImage& image)
{
  std::error_code error;
  const std::filesystem::path path = folder / image.file;
  if (std::filesystem::file_size(path, error) != image.bytes || error)
  {
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes(image.bytes, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return in.gcount() == static_cast<std::streamsize>(bytes.size()) &&
         pngCrc32(bytes.data(), bytes.size()) == image.crc32;
}

MergeReport mergeDataset(const std::filesystem::path& folder)
{
  std::vector<std::filesystem::path> manifests;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
  {
    const std::string name = entry.path().filename().string();
    if (name.rfind("manifest-shard-", 0) == 0 && entry.path().extension() == ".jsonl")
    {
      manifests.push_back(entry.path());
    }
  }
  if (error)
  {
    throw std::runtime_error(folder.string() + ": cannot list the folder (" + error.message() + ")");
  }
  if (manifests.empty())
  {
    throw std::runtime_error(folder.string() + ": no shard manifests (manifest-shard-I-of-K.jsonl) to merge");
  }
  std::sort(manifests.begin(), manifests.end());
  std::optional<DatasetSpec> spec;
  std::map<std::uint64_t, std::pair<DatasetItem, std::string>> items; // item -> (record, manifest)
  std::vector<std::string> problems;
  for (const std::filesystem::path& path : manifests)
  {
    ShardManifest m = readDatasetManifest(path);
    if (!spec)
    {
      spec = m.spec;
    }
    else if (!(m.spec == *spec))
    {
      throw std::runtime_error(path.string() + ": another dataset than " + manifests.front().string() +
                               " (seed, count, sampler, size, views, lights, source or version differ)");
    }
    if (m.lastLineCut)
    {
      problems.push_back(path.filename().string() + " ends in a line cut short (rerun that shard to finish it)");
    }
    for (DatasetItem& item : m.items)
    {
      const std::uint64_t index = item.item;
      const auto [at, added] = items.try_emplace(index, std::move(item), path.filename().string());
      if (!added)
      {
        problems.push_back("item " + std::to_string(index) + " is in both " + at->second.second + " and " +
                           path.filename().string());
      }
    }
  }
  std::vector<std::uint64_t> missing;
  for (std::uint64_t i = 0; i < spec->count; ++i)
  {
    if (!items.count(i))
    {
      missing.push_back(i);
    }
  }
  if (!missing.empty())
  {
    std::string list;
    for (size_t k = 0; k < missing.size() && k < 20; ++k)
    {
      list += (k ? ", " : "") + std::to_string(missing[k]);
    }
    problems.push_back(model::countOf(missing.size(), "item") + " missing: " + list +
                       (missing.size() > 20 ? ", ..." : ""));
  }
  for (const auto& [index, entry] : items)
  {
    for (const DatasetImage& image : entry.first.images)
    {
      if (!imageIsWhole(folder, image))
      {
        problems.push_back(image.file + " (item " + std::to_string(index) + ") is missing or not whole");
        break;
      }
    }
    if (problems.size() > 50)
    {
      break;
    }
  }
  if (!problems.empty())
  {
    std::string text = folder.string() + ": the dataset is not complete:";
    for (const std::string& p : problems)
    {
      text += "\n  " + p;
    }
    throw std::runtime_error(text);
  }
  std::string jsonl = datasetHeaderLine(*spec, std::nullopt) + "\n";
  std::vector<DatasetItem> ordered;
  for (auto& [index, entry] : items)
  {
    jsonl += datasetItemLine(entry.first, spec->mienVersion) + "\n";
    ordered.push_back(std::move(entry.first));
  }
  model::writeFileAtomically(folder / "manifest.jsonl", jsonl);
  model::writeFileAtomically(folder / "manifest.csv", csvOf(*spec, ordered));
  return {spec->count, manifests.size()};
}

} // namespace mien::render
