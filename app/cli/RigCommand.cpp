// `mien rig TARGET`: a rigged face (the default face, or --from SOURCE) carried onto the user's
// mesh by their landmarks (model/transfer/RigTransfer.h), with the source's library and clips, so
// the mesh gains the whole rig in one step. A known topology (MediaPipe's canonical face,
// ICT-FaceKit's head) needs no landmarks file; any other mesh takes --landmarks L.json, or keeps
// the landmarks its project already has.

#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "model/base/FileFormatError.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/generator/KnownTopologies.h"
#include "model/transfer/LandmarkGuess.h"
#include "model/transfer/RigTransfer.h"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace mien::cli
{

namespace
{

struct RigOptions
{
  InputOptions target;
  std::string from;
  std::vector<std::string> head; // the default face's parameters, when it is the source
  std::string landmarks;
  bool guess = false;
  bool mouth = false;
  std::string saveLandmarks;
  std::string output;
  int rounds = model::RigTransferOptions{}.refinementRounds;
  int samples = model::RigTransferOptions{}.samples;
};

// The target's landmarks (with the file's part ranges): the file given, the known topology's, or
// those its project keeps.
model::LandmarkFile targetLandmarks(const RigOptions& options, const model::Face& target, const model::Face& source,
                                    std::string& origin)
{
  if (options.guess)
  {
    const model::LandmarkGuess guess = model::guessLandmarks(source, target);
    std::ostringstream text;
    text << std::setprecision(3) << "a first guess (the source fitted at RMS " << guess.fitRms
         << "; check it in Tools ▸ Landmarks)";
    for (const std::string& left : guess.left)
    {
      text << "; left out: " << left;
    }
    origin = text.str();
    return model::LandmarkFile{guess.landmarks, {}, {}, {}};
  }
  if (!options.landmarks.empty())
  {
    origin = options.landmarks;
    return model::loadLandmarksFile(options.landmarks, target.mesh.vertexCount());
  }
  std::string why;
  if (const auto known = model::recogniseTopology(target.mesh, &why))
  {
    origin = "the known topology " + known->topology->name;
    return *known;
  }
  if (!target.landmarks.empty())
  {
    origin = "the project's own landmarks";
    return model::LandmarkFile{target.landmarks, {}, {}, {}};
  }
  throw std::runtime_error(options.target.file + ": a mesh of " + std::to_string(target.mesh.vertexCount()) +
                           " vertices and " + std::to_string(target.mesh.triangleCount()) +
                           " triangles is not a topology Mien knows" + (why.empty() ? "" : " (" + why + ")") +
                           ": give its landmarks with --landmarks L.json (docs/landmarks.md), or place them in the "
                           "workstation (Tools ▸ Landmarks)");
}

int runRig(const RigOptions& options)
{
  const auto started = std::chrono::steady_clock::now();
  model::LoadedProject loaded = options.target.load();
  const model::Face& target = loaded.document.face;
  model::Document source;
  if (!options.from.empty() && !options.head.empty())
  {
    throw std::invalid_argument("--head shapes the built-in face; it does not go with --from (" + options.from + ")");
  }
  if (options.from.empty())
  {
    source = model::defaultDocument(model::parseHeadParameters(options.head));
  }
  else
  {
    InputOptions input;
    input.file = options.from;
    source = input.load().document;
    if (source.face.landmarks.empty())
    {
      throw std::runtime_error(options.from + ": the source face has no landmarks (a project rigged by `mien rig` or "
                                              "the default face has them)");
    }
  }
  std::string origin;
  const model::LandmarkFile landmarks = targetLandmarks(options, target, source.face, origin);
  model::RigTransferOptions transfer;
  transfer.refinementRounds = options.rounds;
  transfer.samples = options.samples;
  transfer.carryMouth = options.mouth;
  transfer = model::transferOptionsFor(landmarks, transfer);
  model::RigTransferReport report;
  model::Document out;
  try
  {
    out.face = model::transferRig(source.face, target, landmarks.landmarks, transfer, &report);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error(std::string(e.what()) + "; nothing was written");
  }
  out.library = source.library;
  out.clips = source.clips;
  model::saveProject(out, options.output);
  if (!options.saveLandmarks.empty())
  {
    model::saveLandmarksFile(landmarks.landmarks, options.saveLandmarks);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::cout << options.target.file << ": landmarks from " << origin << " (" << report.landmarkPairs << " paired with "
            << (options.from.empty() ? std::string("the default face") : options.from) << ")\n"
            << std::setprecision(3) << "warp: scale " << report.scale << ", landmark residual RMS "
            << report.landmarkRms << " (max " << report.landmarkMax << " at " << report.worstLandmark << "), "
            << report.surfacePairs << " surface pairs at RMS " << report.surfaceRms << '\n'
            << "rig: " << out.face.rig.muscles.size() << " muscles, " << out.face.tags.tags().size() << " tags, "
            << out.library.expressions().size() << " expressions, " << out.clips.size() << " clips\n";
  for (const std::string& note : report.notes)
  {
    std::cout << "note: " << note << '\n';
  }
  std::cout << "wrote " << options.output << " in " << std::setprecision(2) << seconds << " s\n";
  return 0;
}

} // namespace

Runner addRigCommand(CLI::App& app)
{
  auto options = std::make_shared<RigOptions>();
  CLI::App* command = app.add_subcommand(
    "rig", "Rig a mesh in one step: carry the default face's rig (or SOURCE's) onto TARGET by their landmarks, with "
           "its expression library and clips, and write the rigged project (docs/rigging.md)");
  command->add_option("TARGET", options->target.file, "The mesh to rig (any file an importer reads, or a project)")
    ->required();
  command->add_option("--importer", options->target.importer, "Read TARGET with this importer (`mien plugins`)");
  command->add_option("--read-option", options->target.importerOptions,
                      "NAME=VALUE: an option of TARGET's importer; repeatable");
  command->add_option("--from", options->from,
                      "The rigged face to carry over (a project with landmarks; default: "
                      "the built-in face)");
  addHeadOption(*command, options->head);
  command->add_option("--landmarks", options->landmarks,
                      "TARGET's landmarks (JSON, docs/landmarks.md); not needed for a known topology");
  command
    ->add_flag("--guess-landmarks", options->guess,
               "Guess TARGET's landmarks by fitting the source face to it (a first guess: check it, "
               "e.g. with --save-landmarks and Tools ▸ Landmarks)")
    ->excludes("--landmarks");
  command->add_option("--save-landmarks", options->saveLandmarks,
                      "Also write the landmarks used to this file (JSON), to check or correct them");
  command->add_option("-o,--output", options->output, "The project to write (.mien), atomically")->required();
  command->add_flag("--mouth", options->mouth,
                    "Where TARGET has no mouth parts (a face mask), carry the source's teeth, gums, tongue and mouth "
                    "lining in behind its lips (their vertices after TARGET's own)");
  command->add_option("--rounds", options->rounds, "Closest-point rounds after the landmark warp")
    ->check(CLI::Range(0, 6))
    ->capture_default_str();
  command->add_option("--samples", options->samples, "Source skin vertices paired with TARGET's surface per round")
    ->check(CLI::Range(10, 5000))
    ->capture_default_str();
  return [command, options]() { return command->parsed() ? runRig(*options) : -1; };
}

} // namespace mien::cli
