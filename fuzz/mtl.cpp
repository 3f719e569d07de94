// The MTL reader (parseMtl, as readObj for each mtllib): newmtl, Kd and map_Kd. What it reads
// must be sane (names of 1 to 256 bytes of UTF-8, maps UTF-8, colours in 0..1, within the part
// limit) and read back the same when written out again as MTL.

#include "FuzzSupport.h"
#include "model/base/JsonText.h"
#include "model/base/Limits.h"
#include "model/formats/ObjFile.h"

#include <charconv>

namespace
{

std::string floatText(float f)
{
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, f).ptr);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  using namespace mien::model;
  std::map<std::string, ObjMaterial> materials;
  try
  {
    materials = parseMtl(fuzz::text(data, size), "fuzz.mtl");
  }
  catch (const FileFormatError& e)
  {
    fuzz::outcome("refused", e.what());
    return 0;
  }
  if (materials.size() > limits::maxMeshParts)
  {
    fuzz::propertyFailed("more materials than the part limit", std::to_string(materials.size()));
  }
  std::string written;
  for (const auto& [name, material] : materials)
  {
    // Names become parts' names and maps the texture's path, both saved in projects.
    if (name.empty() || name.size() > limits::maxNameBytes || !isValidUtf8(name))
    {
      fuzz::propertyFailed("a material name not of 1 to 256 bytes of UTF-8", name);
    }
    if (!isValidUtf8(material.diffuseMap) || material.diffuseMap.size() > limits::maxStringBytes)
    {
      fuzz::propertyFailed("material \"" + name + "\": map_Kd not UTF-8 of at most 4096 bytes", material.diffuseMap);
    }
    if (material.diffuse && ((material.diffuse->array() < 0.0f).any() || (material.diffuse->array() > 1.0f).any()))
    {
      fuzz::propertyFailed("material \"" + name + "\": Kd outside 0..1", name);
    }
    written += "newmtl " + name + "\n";
    if (material.diffuse)
    {
      const Eigen::Vector3f& kd = *material.diffuse;
      written += "Kd " + floatText(kd[0]) + " " + floatText(kd[1]) + " " + floatText(kd[2]) + "\n";
    }
    if (!material.diffuseMap.empty())
    {
      written += "map_Kd " + material.diffuseMap + "\n";
    }
  }
  try
  {
    const std::map<std::string, ObjMaterial> back = parseMtl(written, "written.mtl");
    bool same = back.size() == materials.size();
    for (auto a = materials.cbegin(), b = back.cbegin(); same && a != materials.end(); ++a, ++b)
    {
      same =
        a->first == b->first && a->second.diffuse == b->second.diffuse && a->second.diffuseMap == b->second.diffuseMap;
    }
    if (!same)
    {
      fuzz::propertyFailed("write -> read changed the materials", written);
    }
  }
  catch (const FileFormatError& e)
  {
    fuzz::propertyFailed("materials that were read do not read back after writing", e.what());
  }
  fuzz::outcome("accepted", std::to_string(materials.size()) + " materials");
  return 0;
}
