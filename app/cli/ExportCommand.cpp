#include "Commands.h"

#include "AtomicFile.h"
#include "ObjFile.h"
#include "PoseEvaluator.h"
#include "PoseOptions.h"
#include "DocumentLoader.h"

#include <iostream>
#include <memory>
#include <sstream>

namespace mien::cli
{

using app::loadDocument;
using app::registry;
namespace
{

struct ExportOptions
{
  std::string file;
  std::string importer; // forced by name; empty: the best-scoring one
  std::string output;
  bool faceOnly = false;
  bool normals = false;
  PoseOptions pose;
};

int runExport(const ExportOptions& options)
{
  const LoadedProject loaded = loadDocument(options.file, options.importer);
  for (const std::string& warning : loaded.warnings)
  {
    std::cerr << "warning: " << warning << '\n';
  }
  const Document& doc = loaded.document;
  const PrimitiveValues values = options.pose.resolve(doc);
  PosedFace posed;
  PoseEvaluator(doc.face).evaluate(values, posed);

  const Face& face = doc.face;
  std::vector<ObjObject> objects{
    {"face", &posed.positions, options.normals ? &posed.normals : nullptr, &face.mesh.triangles()}};
  if (!options.faceOnly)
  {
    if (!face.leftEye.empty())
    {
      objects.push_back({"left_eye", &posed.leftEyePositions,
                         options.normals ? &posed.leftEyeNormals : nullptr, &face.leftEye.triangles()});
    }
    if (!face.rightEye.empty())
    {
      objects.push_back({"right_eye", &posed.rightEyePositions,
                         options.normals ? &posed.rightEyeNormals : nullptr, &face.rightEye.triangles()});
    }
  }
  std::ostringstream text;
  writeObj(text, objects);
  writeFileAtomically(options.output, text.str());
  return 0;
}

} // namespace

Runner addExportCommand(CLI::App& app)
{
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
    "export", "Write the posed mesh as OBJ: the face first, in its own vertex order and units, "
              "then the eyeballs");
  command->add_option("FILE", options->file, "A Mien project (.mien) or a Waters face data folder (default: the built-in face)");
  command->add_option("--importer", options->importer, "Read FILE with this importer (`mien plugins` lists them)");
  command->add_option("-o,--output", options->output, "Output file (.obj)")->required();
  command->add_flag("--face-only", options->faceOnly, "Leave the eyeballs out");
  command->add_flag("--normals", options->normals, "Also write vertex normals (vn)");
  options->pose.addTo(*command);
  return [command, options]() { return command->parsed() ? runExport(*options) : -1; };
}

} // namespace mien::cli
