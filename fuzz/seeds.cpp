// mien_fuzz_seeds OUT: writes seed inputs made from the default document into OUT/<target>/
// (scripts/fuzz runs it before fuzzing). Generated rather than kept in the repository: they
// follow the default face and the writers as those change. The mesh importers' seeds (PLY, OFF,
// STL) are the default skin written here by hand, as Mien writes none of those formats.

#include "model/base/JsonText.h"
#include "model/formats/ObjFile.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace
{

std::string floatText(float f)
{
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, f).ptr);
}

template <typename T>
void put(std::string& out, T value)
{
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T)); // little-endian, as the files say
  out.append(raw, sizeof(T));
}

// The mesh in the formats the mesh importers read: ASCII and binary PLY (with colours), OFF and
// binary STL (part of it).
void writeMeshFormats(const mien::model::TriangleMesh& mesh, const auto& write)
{
  const Eigen::Matrix3Xf& p = mesh.restPositions();
  const Eigen::Matrix3Xi& t = mesh.triangles();
  const std::string header = "ply\nformat FORMAT 1.0\nelement vertex " + std::to_string(p.cols()) +
                             "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                             "property uchar green\nproperty uchar blue\nelement face " +
                             std::to_string(t.cols()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string ascii = header, binary = header,
              off = "OFF\n" + std::to_string(p.cols()) + " " + std::to_string(t.cols()) + " 0\n";
  ascii.replace(ascii.find("FORMAT"), 6, "ascii");
  binary.replace(binary.find("FORMAT"), 6, "binary_little_endian");
  for (Eigen::Index v = 0; v < p.cols(); ++v)
  {
    const std::string xyz = floatText(p(0, v)) + " " + floatText(p(1, v)) + " " + floatText(p(2, v));
    ascii += xyz + " 200 150 " + std::to_string(v % 256) + "\n";
    off += xyz + "\n";
    for (int c = 0; c < 3; ++c)
    {
      put(binary, p(c, v));
    }
    binary += std::string("\xc8\x96") + static_cast<char>(v % 256);
  }
  // STL: the first 64 triangles only. Every triangle costs a binary STL 50 bytes, and the fuzzer
  // makes no inputs larger than its largest seed (with the whole skin, 23 kB, the target ran at
  // under 100 executions a second).
  const Eigen::Index stlTriangles = std::min<Eigen::Index>(t.cols(), 64);
  std::string stl(80, ' ');
  stl.replace(0, 15, "Mien default 1\n");
  put(stl, static_cast<std::uint32_t>(stlTriangles));
  for (Eigen::Index f = 0; f < t.cols(); ++f)
  {
    const std::string face =
      "3 " + std::to_string(t(0, f)) + " " + std::to_string(t(1, f)) + " " + std::to_string(t(2, f)) + "\n";
    ascii += face;
    off += face;
    binary += '\3';
    for (int c = 0; c < 3; ++c)
    {
      put(binary, t(c, f));
    }
    if (f >= stlTriangles)
    {
      continue;
    }
    const Eigen::Vector3f n = mesh.triangleCross(p, static_cast<int>(f)).normalized();
    for (int c = 0; c < 3; ++c)
    {
      put(stl, n[c]);
    }
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        put(stl, p(c, t(k, f)));
      }
    }
    put(stl, std::uint16_t{0});
  }
  write("ply", "default-ascii.ply", ascii);
  write("ply", "default-binary.ply", binary);
  write("off", "default.off", off);
  write("stl", "default.stl", stl);
}

} // namespace

int main(int argc, char** argv)
{
  using namespace mien;
  using namespace mien::model;
  namespace fs = std::filesystem;
  if (argc != 2)
  {
    std::cerr << "usage: mien_fuzz_seeds OUT\n";
    return 2;
  }
  const fs::path out = argv[1];
  const auto write = [&](const char* target, const std::string& name, const std::string& text) {
    fs::create_directories(out / target);
    std::ofstream(out / target / name, std::ios::binary) << text;
  };
  // A coarse head keeps the seed small; libFuzzer's inputs grow no larger than its seeds.
  const Document doc = defaultDocument({.triangles = 200});
  write("project", "default.mien", projectToText(doc));
  Document everyKind = doc; // a sphincter and a sheet after the linear muscles: the kinds' fields
  Muscle mouth;
  mouth.name = "Orbicularis_Oris";
  mouth.kind = MuscleKind::Sphincter;
  Muscle brow;
  brow.name = "Frontalis";
  brow.kind = MuscleKind::Sheet;
  everyKind.face.rig.muscles.push_back(mouth);
  everyKind.face.rig.muscles.push_back(brow);
  write("project", "every-kind.mien", projectToText(everyKind));
  Document meshOnly = doc; // the smallest valid project: the skin and an empty rig
  meshOnly.face.rig.muscles.clear();
  meshOnly.face.tags = {};
  meshOnly.face.rig.jaw.tag.clear();
  meshOnly.face.rig.leftEyelid.tag.clear();
  meshOnly.face.rig.rightEyelid.tag.clear();
  meshOnly.face.leftEye = {};
  meshOnly.face.rightEye = {};
  meshOnly.library = {};
  meshOnly.clips.clear();
  write("project", "mesh-only.mien", projectToText(meshOnly));
  write("library", "default.json", libraryToText(doc.library));
  std::ostringstream obj;
  writeObj(obj, {{"skin", &doc.face.mesh.restPositions(), nullptr, &doc.face.mesh.triangles()}});
  write("obj", "default.obj", obj.str());
  writeMeshFormats(doc.face.mesh, write);
  for (const Clip& clip : doc.clips)
  {
    for (const auto& [primitive, curve] : clip.curves)
    {
      write("curve", clip.name + "-" + primitive + ".json", toJsonText(nlohmann::ordered_json(toJson(curve))));
    }
  }
  return 0;
}
