#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "common/DocumentLoader.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace mien::cli
{

namespace
{

struct ImportCheckOptions
{
  InputOptions input;
};

// Which importer reads the file (every importer's score, best first), then a real read: the
// counts of what came in and the warnings. Exit code 1 when no importer can read it or the read
// fails.
int runImportCheck(const ImportCheckOptions& options)
{
  const plugin::Registry& registry = app::registry();
  std::vector<std::pair<int, std::string>> scores;
  for (const auto& importer : registry.importers())
  {
    scores.emplace_back(importer->score(options.input.file), importer->name());
  }
  std::stable_sort(scores.begin(), scores.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::cout << options.input.file << '\n' << "  scores:";
  for (const auto& [score, name] : scores)
  {
    if (score > 0)
    {
      std::cout << ' ' << name << '=' << score;
    }
  }
  std::cout << '\n';
  const plugin::Importer& chosen = registry.importerFor(options.input.file, options.input.importer);
  std::cout << "  importer: " << chosen.name() << (options.input.importer.empty() ? " (best score)" : " (forced)")
            << '\n';
  const model::LoadedProject loaded =
    app::loadDocument(options.input.file, options.input.importer, optionText(options.input.importerOptions));
  const model::Face& face = loaded.document.face;
  std::cout << "  read: " << face.mesh.vertexCount() << " vertices, " << face.mesh.triangleCount() << " triangles, "
            << face.parts.size() << " parts, " << (face.uvs.cols() > 0 ? "UVs, " : "")
            << (face.skinColours.cols() > 0 ? "vertex colours, " : "")
            << (face.baseColourTexture.empty() ? "" : "texture " + face.baseColourTexture.string() + ", ")
            << (face.baseColourImage.empty()
                  ? ""
                  : std::string("embedded texture (") + model::imageMimeType(face.baseColourImage.format) + ", " +
                      std::to_string(face.baseColourImage.bytes.size()) + " bytes), ")
            << face.rig.muscles.size() << " muscles, " << face.tags.tags().size() << " tags, "
            << loaded.document.library.size() << " expressions, " << loaded.document.clips.size() << " clips, "
            << face.morphTargets.size() << " morph targets\n";
  for (const model::MeshPart& part : face.parts)
  {
    std::cout << "  part " << part.name << ": " << part.triangles.size() << " triangles";
    if (part.colour)
    {
      std::cout << ", colour " << (*part.colour)[0] << ' ' << (*part.colour)[1] << ' ' << (*part.colour)[2];
    }
    std::cout << '\n';
  }
  std::cout << "  warnings: " << loaded.warnings.size() << '\n';
  for (const std::string& warning : loaded.warnings)
  {
    std::cout << "    " << warning << '\n';
  }
  return 0;
}

} // namespace

Runner addImportCheckCommand(CLI::App& app)
{
  auto options = std::make_shared<ImportCheckOptions>();
  CLI::App* command = app.add_subcommand(
    "import-check", "Report which importer would read FILE and its score, then read it and print what came in "
                    "and the warnings");
  options->input.addTo(*command);
  command->get_option("FILE")->required();
  return [command, options]() { return command->parsed() ? runImportCheck(*options) : -1; };
}

} // namespace mien::cli
