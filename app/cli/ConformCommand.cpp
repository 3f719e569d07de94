// `mien conform --landmarks L.json [--scan SCAN] -o OUT.mien`: the default head made a person's
// (model/transfer/Conform.h): warped to their landmarks and, given a scan, fitted to its surface,
// keeping its topology, rig, eyes, lids, tags, landmarks, expression library and clips.

#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/transfer/Conform.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

namespace mien::cli
{

namespace
{

struct ConformCommandOptions
{
  InputOptions scan;
  std::string landmarks;
  std::string output;
  std::vector<std::string> head; // the default head's parameters, before it is conformed
  int rounds = model::ConformOptions{}.rounds;
  int samples = model::ConformOptions{}.samples;
  bool noSnap = false;
};

int runConform(const ConformCommandOptions& options)
{
  const auto started = std::chrono::steady_clock::now();
  std::optional<model::LoadedProject> scan;
  if (!options.scan.file.empty())
  {
    scan = options.scan.load();
  }
  const model::Landmarks landmarks =
    model::loadLandmarksFile(options.landmarks, scan ? scan->document.face.mesh.vertexCount() : -1).landmarks;
  model::Document head = model::defaultDocument(model::parseHeadParameters(options.head));
  model::ConformOptions conform;
  conform.rounds = options.rounds;
  conform.samples = options.samples;
  conform.snap = !options.noSnap;
  model::ConformReport report;
  model::Document out;
  try
  {
    out.face = model::conformHead(head.face, landmarks, scan ? &scan->document.face : nullptr, conform, &report);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(options.landmarks + ": " + e.what() + "; nothing was written");
  }
  out.library = head.library;
  out.clips = head.clips;
  model::saveProject(out, options.output);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << std::setprecision(3) << "warp: scale " << report.scale << ", " << report.landmarks.size()
            << " landmarks, residual RMS " << report.landmarkRms << " (max " << report.landmarkMax << " at "
            << report.worstLandmark << ")\n";
  if (scan)
  {
    std::cout << "fit to " << options.scan.file << ": " << report.faceVertices << " face-region vertices, "
              << report.surfacePairs << " surface pairs in the last round, " << report.snapped << " placed on the scan"
              << (report.snapBackoffs > 0 ? " (loosened " + std::to_string(report.snapBackoffs) +
                                              " times where it made the skin cross itself or stretched it by half)"
                                          : std::string())
              << "; distance to the scan RMS " << report.surfaceRms << ", 95th percentile " << report.surfaceP95
              << '\n';
  }
  for (const model::LandmarkResidual& l : report.landmarks)
  {
    std::cout << "landmark " << l.name << ": " << l.distance << '\n';
  }
  for (const std::string& note : report.notes)
  {
    std::cout << "note: " << note << '\n';
  }
  std::cout << "rig: " << out.face.rig.muscles.size() << " muscles, " << out.face.tags.tags().size() << " tags, "
            << out.library.expressions().size() << " expressions, " << out.clips.size() << " clips\n"
            << "wrote " << options.output << " in " << std::setprecision(2) << seconds << " s\n";
  return 0;
}

} // namespace

Runner addConformCommand(CLI::App& app)
{
  auto options = std::make_shared<ConformCommandOptions>();
  CLI::App* command = app.add_subcommand(
    "conform", "Make the default head a person's: warp it to their landmarks and fit it to their scan, keeping its "
               "topology, rig, eyes, lids, expression library and clips (docs/rigging.md)");
  command
    ->add_option("--landmarks", options->landmarks,
                 "The person's landmarks (JSON, docs/landmarks.md): points, or vertices of SCAN")
    ->required();
  command->add_option("--scan", options->scan.file, "The person's scan (any mesh an importer reads) to fit to");
  command->add_option("--importer", options->scan.importer, "Read SCAN with this importer (`mien plugins`)");
  command->add_option("--read-option", options->scan.importerOptions,
                      "NAME=VALUE: an option of SCAN's importer; repeatable");
  command->add_option("-o,--output", options->output, "The project to write (.mien), atomically")->required();
  addHeadOption(*command, options->head);
  command->add_option("--rounds", options->rounds, "Closest-point rounds with a scan")
    ->check(CLI::Range(0, 8))
    ->capture_default_str();
  command->add_option("--samples", options->samples, "Face-region vertices paired with the scan per round")
    ->check(CLI::Range(10, 5000))
    ->capture_default_str();
  command->add_flag("--no-snap", options->noSnap, "Leave out the last step that puts the face region onto the scan");
  return [command, options]() { return command->parsed() ? runConform(*options) : -1; };
}

} // namespace mien::cli
