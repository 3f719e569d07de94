#pragma once
// What the clip importer tests share: the take fixtures (tests/data/takes), reading a take the
// way the program does (by score, or with a named importer) and its error, and a take's channels.

#include "ImporterFixture.h"
#include "model/vocabulary/Take.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mien::plugin
{

inline const std::filesystem::path takes = std::filesystem::path(MIEN_SOURCE_DIR) / "tests" / "data" / "takes";

inline std::string fileText(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ClipImport : public ImporterTest
{
protected:
  TakeResult readTake(const std::filesystem::path& path, const OptionText& options = {})
  {
    return readTakeWith(registry_.clipImporterFor(path), path, options);
  }
  std::string takeError(const std::filesystem::path& path, const std::string& importer = "")
  {
    try
    {
      readTakeWith(registry_.clipImporterFor(path, importer), path);
    }
    catch (const model::FileFormatError& e)
    {
      return e.what();
    }
    return "no error";
  }
};

inline const model::TakeChannel& channel(const model::Take& take, const std::string& name)
{
  for (const model::TakeChannel& c : take.channels)
  {
    if (c.name == name)
    {
      return c;
    }
  }
  throw std::runtime_error("no channel " + name);
}

inline std::map<std::string, float> weightsAt(const model::Take& take, std::size_t f)
{
  std::map<std::string, float> weights;
  for (const model::TakeChannel& c : take.channels)
  {
    weights[c.name] = c.values[f];
  }
  return weights;
}

} // namespace mien::plugin
