// `mien analyze`: the primitive values with which the rig of FILE (or the default face)
// reproduces a target shape (model/analysis/ExpressionFit.h), printed with the residuals; with
// -o, kept as a library expression of the document. --target-dir fits every mesh in a folder, one
// expression each, with a table of residuals (also as CSV with --report). --refine-layer makes
// each shape, named by a unit of a vocabulary layer, that unit's primitives in a refined copy of
// the layer (RefineLayer.h).

#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "cli/RefineLayer.h"
#include "common/DocumentLoader.h"
#include "common/TargetShape.h"
#include "model/analysis/ExpressionFit.h"
#include "model/analysis/SequenceClip.h"
#include "model/base/AtomicFile.h"
#include "model/formats/ProjectFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

namespace mien::cli
{

namespace
{

namespace fs = std::filesystem;

struct AnalyzeOptions
{
  InputOptions input;
  std::string target;
  std::string landmarks;
  std::string points;
  std::string targetDir;
  std::string sequence;
  std::string animation;
  bool morphTargets = false;
  std::string shapes;
  double fps = 30.0;
  float smoothness = 1e-4f;
  double keyTolerance = 1e-3;
  std::string mask;
  std::string name;
  std::string output;
  std::string refineLayer;
  std::string report;
  std::vector<std::string> free;
  std::vector<std::string> bounds;
  float neutral = 1e-6f;
  float l1 = 0.0f;
};

std::map<std::string, std::pair<float, float>> parseBounds(const std::vector<std::string>& items)
{
  std::map<std::string, std::pair<float, float>> bounds;
  for (const std::string& item : items)
  {
    const size_t eq = item.find('=');
    const size_t colon = item.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
    {
      throw std::invalid_argument("--bound " + item + ": expected NAME=LOW:HIGH");
    }
    try
    {
      size_t used = 0;
      const std::string low = item.substr(eq + 1, colon - eq - 1);
      const std::string high = item.substr(colon + 1);
      const float lo = std::stof(low, &used);
      if (used != low.size())
      {
        throw std::invalid_argument(low);
      }
      const float hi = std::stof(high, &used);
      if (used != high.size())
      {
        throw std::invalid_argument(high);
      }
      bounds[item.substr(0, eq)] = {lo, hi};
    }
    catch (const std::exception&)
    {
      throw std::invalid_argument("--bound " + item + ": expected NAME=LOW:HIGH with two numbers");
    }
  }
  return bounds;
}

// --mask NAME: a tag's weights, or 1 on the vertices of a part of that name (the skin, the ears).
std::vector<float> maskWeights(const model::Face& face, const std::string& mask)
{
  std::vector<float> weights(static_cast<size_t>(face.mesh.vertexCount()), 0.0f);
  if (const model::Tag* tag = face.tags.find(mask))
  {
    for (size_t i = 0; i < tag->vertices.size(); ++i)
    {
      weights[static_cast<size_t>(tag->vertices[i])] = tag->weights[i];
    }
    return weights;
  }
  const auto part =
    std::find_if(face.parts.begin(), face.parts.end(), [&](const model::MeshPart& p) { return p.name == mask; });
  if (part != face.parts.end())
  {
    for (const int t : part->triangles)
    {
      for (int c = 0; c < 3; ++c)
      {
        weights[static_cast<size_t>(face.mesh.triangles()(c, t))] = 1.0f;
      }
    }
    return weights;
  }
  std::string known;
  for (const model::Tag& t : face.tags.tags())
  {
    known += (known.empty() ? "" : ", ") + t.name;
  }
  std::string parts;
  for (const model::MeshPart& p : face.parts)
  {
    parts += (parts.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("--mask " + mask + ": no tag or part of that name (the face's tags: " +
                              (known.empty() ? std::string("none") : known) +
                              "; its parts: " + (parts.empty() ? std::string("none") : parts) + ")");
}

void printFit(const std::string& target, const model::FitResult& fit, const model::PrimitiveSet& primitives)
{
  std::printf("target      %s\n", target.c_str());
  std::printf("fit         %d iterations, %d poses evaluated%s\n", fit.iterations, fit.evaluations,
              fit.converged ? ", converged" : (fit.cancelled ? ", cancelled" : ", stopped at the iteration limit"));
  std::printf("residual    rms %.4g, max %.4g (%.3g%% and %.3g%% of the head's size %.4g)\n",
              static_cast<double>(fit.rms), static_cast<double>(fit.max), 100.0 * fit.rms / fit.size,
              100.0 * fit.max / fit.size, static_cast<double>(fit.size));
  std::printf("explained   %.2f%% of the target's displacement (its rms %.4g)\n", 100.0 * fit.explained,
              static_cast<double>(fit.targetRms));
  std::printf("values\n");
  for (int i = 0; i < primitives.size(); ++i)
  {
    const float value = fit.values[static_cast<size_t>(i)];
    if (std::fabs(value - primitives[i].defaultValue) > 1e-4f)
    {
      std::printf("  %-32s %9.4f %s\n", primitives[i].name.c_str(), static_cast<double>(value),
                  primitives[i].unit.c_str());
    }
  }
  std::printf("regions (worst first)\n");
  for (const model::FitRegion& region : fit.regions)
  {
    std::printf("  %-10s %6d points  rms %.4g  max %.4g\n", region.name.c_str(), region.points,
                static_cast<double>(region.rms), static_cast<double>(region.max));
  }
  for (const model::FitConfusion& c : fit.confusable)
  {
    std::printf("cannot tell apart: %s and %s (they move the points alike, %.3f): their values may differ from "
                "the ones that made the shape\n",
                c.first.c_str(), c.second.c_str(), static_cast<double>(c.similarity));
  }
  if (!fit.unreached.empty())
  {
    std::string names;
    for (const std::string& n : fit.unreached)
    {
      names += (names.empty() ? "" : ", ") + n;
    }
    std::printf("left at rest (they move none of the target's points): %s\n", names.c_str());
  }
  if (!fit.atBound.empty())
  {
    std::string names;
    for (const std::string& n : fit.atBound)
    {
      names += (names.empty() ? "" : ", ") + n;
    }
    std::printf("held at a bound (the shape asks for more; widen with --bound NAME=LOW:HIGH): %s\n", names.c_str());
  }
}

// The meshes of a folder an importer reads, by name; with `sparse`, also landmark files (.json)
// and point files (.csv, .txt), a tracker's frames.
std::vector<fs::path> targetsIn(const fs::path& dir, bool sparse = false)
{
  if (!fs::is_directory(dir))
  {
    throw std::runtime_error(dir.string() + ": not a folder");
  }
  static const std::set<std::string> meshes{".obj", ".ply", ".off", ".stl"};
  static const std::set<std::string> points{".json", ".csv", ".txt"};
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir))
  {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (entry.is_regular_file() && (meshes.count(ext) != 0 || (sparse && points.count(ext) != 0)))
    {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
  {
    throw std::runtime_error(dir.string() + ": no meshes (OBJ, PLY, OFF, STL)" +
                             (sparse ? std::string(", landmark files (.json) or point files (.csv, .txt)") : "") +
                             " in it");
  }
  return files;
}

// The number a frame's file name ends with ("take_0012.obj": 12), for ordering a sequence; -1
// for a name without one.
long frameNumber(const fs::path& path)
{
  const std::string stem = path.stem().string();
  size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1])))
  {
    --end;
  }
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1])))
  {
    --begin;
  }
  return begin == end ? -1 : std::stol(stem.substr(begin, std::min<size_t>(end - begin, 15)));
}

// One frame of --sequence by its kind: a mesh (the whole face), a landmarks file (.json) or a
// points file (.csv, .txt: vertices of the face).
model::FitTarget readFrame(const fs::path& path, const model::Face& face)
{
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json")
  {
    return app::readLandmarkTarget(path, face);
  }
  if (ext == ".csv" || ext == ".txt")
  {
    return app::readPointsTarget(path, face);
  }
  return {app::readTargetShape(path, face), {}};
}

// A morph-weight animation of FILE (or of --shapes S's, the same mesh) as frames at --fps: at each
// frame the rest shape moved by its targets at the animation's weights then.
std::vector<model::FitTarget> animationFrames(const AnalyzeOptions& options, const model::LoadedProject& loaded,
                                              const model::Face& face, std::string& described)
{
  model::LoadedProject other;
  const model::LoadedProject* holder = &loaded;
  if (!options.shapes.empty())
  {
    other = app::loadDocument(options.shapes);
    holder = &other;
    (void)app::readTargetShape(options.shapes, face); // the same mesh, or a clear error
  }
  const std::string file = !options.shapes.empty()      ? options.shapes
                           : options.input.file.empty() ? std::string("the default face")
                                                        : options.input.file;
  const auto& animations = holder->morphAnimations;
  const auto it = std::find_if(animations.begin(), animations.end(),
                               [&](const model::MorphAnimation& a) { return a.name == options.animation; });
  if (it == animations.end())
  {
    std::string names;
    for (const model::MorphAnimation& a : animations)
    {
      names += (names.empty() ? "" : ", ") + a.name;
    }
    throw std::runtime_error(file + ": no morph-weight animation named \"" + options.animation + "\" (" +
                             (names.empty() ? std::string("it has none") : "it has: " + names) + ")");
  }
  if (!(options.fps > 0) || options.fps > 1000)
  {
    throw std::invalid_argument("--fps: give a frame rate above 0 and at most 1000");
  }
  const auto& targets = holder->document.face.morphTargets;
  const int n = face.mesh.vertexCount();
  const double end = it->times.back();
  const int count = static_cast<int>(std::floor(end * options.fps + 1e-9)) + 1;
  std::vector<model::FitTarget> frames;
  for (int f = 0; f < count; ++f)
  {
    const Eigen::VectorXf w = model::morphWeightsAt(*it, f / options.fps);
    Eigen::Matrix3Xf positions = holder->document.face.mesh.restPositions().leftCols(n);
    for (Eigen::Index k = 0; k < w.size(); ++k)
    {
      if (w(k) != 0.0f)
      {
        positions += w(k) * targets[static_cast<size_t>(k)].deltas.leftCols(n);
      }
    }
    frames.push_back({std::move(positions), {}});
  }
  described = file + ", animation " + it->name;
  return frames;
}

int runSequence(const AnalyzeOptions& options, const model::LoadedProject& loaded, model::Document& doc,
                const model::FitOptions& fitOptions)
{
  std::vector<model::FitTarget> frames;
  std::string described, first, last;
  if (!options.animation.empty())
  {
    frames = animationFrames(options, loaded, doc.face, described);
    first = "0 s";
    last = std::to_string(static_cast<double>(frames.size() - 1) / options.fps) + " s";
  }
  else
  {
    std::vector<fs::path> files = targetsIn(options.sequence, true);
    std::stable_sort(files.begin(), files.end(),
                     [](const fs::path& a, const fs::path& b) { return frameNumber(a) < frameNumber(b); });
    for (const fs::path& path : files) // every frame read and checked before the first is fitted
    {
      frames.push_back(readFrame(path, doc.face));
    }
    described = options.sequence;
    first = files.front().filename().string();
    last = files.back().filename().string();
  }
  const std::vector<model::FitResult> fits =
    model::fitSequence(doc.face, frames, fitOptions, options.smoothness, [&](int frame) {
      std::fprintf(stderr, "\rfitting frame %d of %zu", frame + 1, frames.size());
      return true;
    });
  std::fprintf(stderr, "\n");
  std::vector<model::PrimitiveValues> values;
  float worstRms = 0;
  float worstMax = 0;
  float leastExplained = 1;
  long poses = 0;
  for (const model::FitResult& fit : fits)
  {
    values.push_back(fit.values);
    worstRms = std::max(worstRms, fit.rms);
    worstMax = std::max(worstMax, fit.max);
    leastExplained = std::min(leastExplained, fit.explained);
    poses += fit.evaluations;
  }
  const std::string name = !options.name.empty()        ? options.name
                           : !options.animation.empty() ? options.animation
                                                        : fs::path(options.sequence).filename().string();
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  model::Clip clip = model::clipFromFrames(name, values, primitives, options.fps, options.keyTolerance);
  size_t keys = 0;
  for (const auto& [primitive, curve] : clip.curves)
  {
    keys += curve.keys().size();
  }
  std::printf("sequence    %s: %zu frames at %g fps (%s first, %s last)\n", described.c_str(), fits.size(), options.fps,
              first.c_str(), last.c_str());
  std::printf("fit         %.1f poses evaluated per frame\n",
              static_cast<double>(poses) / static_cast<double>(fits.size()));
  std::printf("residual    worst frame: rms %.4g, max %.4g; least explained %.2f%%\n", static_cast<double>(worstRms),
              static_cast<double>(worstMax), 100.0 * leastExplained);
  std::printf("clip        \"%s\": %zu curves, %zu keys (a key kept where leaving it out would move its curve by "
              "more than %g of the primitive's range)\n",
              name.c_str(), clip.curves.size(), keys, options.keyTolerance);
  if (!options.output.empty())
  {
    const auto same =
      std::find_if(doc.clips.begin(), doc.clips.end(), [&](const model::Clip& c) { return c.name == name; });
    if (same != doc.clips.end())
    {
      std::cerr << "warning: the clip \"" << name << "\" is replaced by the fitted one\n";
      *same = std::move(clip);
    }
    else
    {
      doc.clips.push_back(std::move(clip));
    }
    model::saveProject(doc, options.output);
    std::printf("wrote %s\n", options.output.c_str());
  }
  return 0;
}

int runAnalyze(const AnalyzeOptions& options)
{
  // --landmarks alone is a target (points); with --target it says where on that mesh its points are.
  // --animation NAME plays FILE's morph-weight animation, or --shapes S's.
  const int sources = int(!options.target.empty() || !options.landmarks.empty()) + int(!options.points.empty()) +
                      int(!options.targetDir.empty()) + int(!options.sequence.empty()) + int(options.morphTargets) +
                      int(!options.shapes.empty() || !options.animation.empty());
  if (sources != 1)
  {
    throw std::invalid_argument(
      "give one of --target (with or without --landmarks), --landmarks, --points, --target-dir, --sequence, "
      "--animation, "
      "--morph-targets and "
      "--shapes");
  }
  if ((!options.landmarks.empty() || !options.points.empty()) && !options.mask.empty())
  {
    throw std::invalid_argument("--mask weighs a whole mesh's vertices; a sparse target has its points only");
  }
  model::LoadedProject loaded = options.input.load();
  model::Document& doc = loaded.document;
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  model::FitOptions fitOptions;
  fitOptions.free = options.free;
  fitOptions.bounds = parseBounds(options.bounds);
  fitOptions.neutralWeight = options.neutral;
  fitOptions.l1Weight = options.l1;
  if (!options.mask.empty())
  {
    fitOptions.weights = maskWeights(doc.face, options.mask);
  }
  if (!options.sequence.empty() || !options.animation.empty())
  {
    if (!options.refineLayer.empty())
    {
      throw std::invalid_argument("--refine-layer refines a layer by a shape set, not a sequence");
    }
    return runSequence(options, loaded, doc, fitOptions);
  }
  std::optional<LayerToRefine> layer;
  if (!options.refineLayer.empty())
  {
    if (options.output.empty() || !options.name.empty())
    {
      throw std::invalid_argument("--refine-layer: give -o OUT.json, and no --name (each shape is named by its unit)");
    }
    layer.emplace(options.refineLayer, options.output, primitives);
  }
  // Every target is read (and checked) before the first is fitted, and every one fitted before
  // anything is written: a bad one writes nothing.
  struct Shape
  {
    std::string name;
    std::string source;
    Eigen::Matrix3Xf positions;
    std::vector<int> vertices; // a sparse target's (landmarks): the face's vertices the positions are for
  };
  std::vector<Shape> shapes;
  if (!options.landmarks.empty())
  {
    // The face's landmarks to the file's points, or to where the file's landmarks are on --target.
    model::FitTarget sparse = app::readLandmarkTarget(options.landmarks, doc.face, options.target);
    const fs::path named = options.target.empty() ? fs::path(options.landmarks) : fs::path(options.target);
    shapes.push_back({named.stem().string(),
                      options.landmarks + (options.target.empty() ? "" : " on " + options.target) + " (" +
                        std::to_string(sparse.vertices.size()) + " landmarks)",
                      std::move(sparse.positions), std::move(sparse.vertices)});
  }
  else if (!options.points.empty())
  {
    model::FitTarget sparse = app::readPointsTarget(options.points, doc.face);
    shapes.push_back({fs::path(options.points).stem().string(),
                      options.points + " (" + std::to_string(sparse.vertices.size()) + " vertices)",
                      std::move(sparse.positions), std::move(sparse.vertices)});
  }
  else if (!options.target.empty() || !options.targetDir.empty())
  {
    const std::vector<fs::path> files =
      options.targetDir.empty() ? std::vector<fs::path>{options.target} : targetsIn(options.targetDir);
    for (const fs::path& path : files)
    {
      shapes.push_back({path.stem().string(), path.string(), app::readTargetShape(path, doc.face), {}});
    }
  }
  else
  {
    // Morph targets (blend shapes): FILE's own, or those of another file of the same mesh (a
    // glTF or FBX shape set), each the rest shape moved by its deltas.
    model::LoadedProject other;
    const model::Face* holder = &doc.face;
    if (!options.shapes.empty())
    {
      other = app::loadDocument(options.shapes);
      holder = &other.document.face;
      (void)app::readTargetShape(options.shapes, doc.face); // the same mesh, or a clear error
    }
    const int n = doc.face.mesh.vertexCount();
    for (const model::MorphTarget& morph : holder->morphTargets)
    {
      shapes.push_back({morph.name,
                        "morph target " + morph.name,
                        holder->mesh.restPositions().leftCols(n) + morph.deltas.leftCols(n),
                        {}});
    }
    if (shapes.empty())
    {
      throw std::runtime_error((options.shapes.empty()
                                  ? (options.input.file.empty() ? std::string("the default face") : options.input.file)
                                  : options.shapes) +
                               ": no morph targets to analyse");
    }
  }
  if (!options.name.empty() && shapes.size() > 1)
  {
    throw std::invalid_argument("--name names one expression; a shape set makes one per shape, named by it");
  }
  for (const Shape& shape : shapes)
  {
    if (layer)
    {
      layer->check(shape.name, shape.source); // before anything is fitted
    }
  }
  struct Fitted
  {
    std::string name;
    model::FitResult fit;
  };
  std::vector<Fitted> fitted;
  for (const Shape& shape : shapes)
  {
    model::FitTarget target;
    target.positions = shape.positions;
    target.vertices = shape.vertices;
    Fitted f{options.name.empty() ? shape.name : options.name, model::fitExpression(doc.face, target, fitOptions)};
    if (shapes.size() == 1)
    {
      printFit(shape.source, f.fit, primitives);
    }
    fitted.push_back(std::move(f));
  }
  if (shapes.size() > 1)
  {
    std::printf("%-24s %10s %10s %9s %6s\n", "shape", "rms", "max", "explained", "iter");
    for (const Fitted& f : fitted)
    {
      std::printf("%-24s %10.4g %10.4g %8.2f%% %6d\n", f.name.c_str(), static_cast<double>(f.fit.rms),
                  static_cast<double>(f.fit.max), 100.0 * f.fit.explained, f.fit.iterations);
    }
  }
  if (!options.report.empty())
  {
    std::ostringstream csv;
    csv << "shape,rms,max,explained,target_rms,iterations,converged,worst_region\n";
    for (const Fitted& f : fitted)
    {
      csv << '"' << f.name << "\"," << f.fit.rms << ',' << f.fit.max << ',' << f.fit.explained << ',' << f.fit.targetRms
          << ',' << f.fit.iterations << ',' << (f.fit.converged ? 1 : 0) << ','
          << (f.fit.regions.empty() ? "" : f.fit.regions.front().name) << '\n';
    }
    model::writeFileAtomically(options.report, csv.str());
  }
  if (layer)
  {
    std::vector<model::RefinedUnit> units;
    for (const Fitted& f : fitted)
    {
      units.push_back({f.name, f.fit.values});
    }
    const std::string source = !options.targetDir.empty() ? options.targetDir
                               : !options.shapes.empty()  ? options.shapes
                               : !options.target.empty()  ? options.target
                                                          : options.input.file;
    layer->write(units, source.empty() ? std::string("the default face") : source);
  }
  else if (!options.output.empty())
  {
    size_t replaced = 0;
    for (const Fitted& f : fitted)
    {
      model::Expression expression = model::fromValues(f.name, f.fit.values, primitives);
      expression.description = "analysed from " + f.name + " (rms " + std::to_string(f.fit.rms) + ")";
      if (doc.library.find(f.name) != nullptr)
      {
        std::cerr << "warning: the library's expression \"" << f.name << "\" is replaced by the fit\n";
        doc.library.replace(f.name, std::move(expression));
        ++replaced;
      }
      else
      {
        doc.library.add(std::move(expression));
      }
    }
    model::saveProject(doc, options.output);
    std::printf("wrote %s (%zu expression%s in its library from the fit, %zu of them replacing one of the same name)\n",
                options.output.c_str(), fitted.size(), fitted.size() == 1 ? "" : "s", replaced);
  }
  return 0;
}

} // namespace

Runner addAnalyzeCommand(CLI::App& app)
{
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* command = app.add_subcommand(
    "analyze", "Find the primitive values with which the rig reproduces a target shape (a posed copy of the same "
               "mesh: same vertices, same order), print them with the residuals, and with -o keep them as a "
               "library expression");
  options->input.addTo(*command);
  command->add_option("--target", options->target, "The shape to reproduce (OBJ, PLY, OFF, STL, ...)");
  command->add_option("--landmarks", options->landmarks,
                      "A sparse target: the face's landmarks to this file's points (JSON, docs/landmarks.md), or with "
                      "--target to where the file's landmarks are on that mesh (any topology: a scanned expression)");
  command->add_option("--points", options->points,
                      "A sparse target on the face's own vertices: lines \"VERTEX X Y Z\" (a tracker's points; CSV "
                      "or blank-separated)");
  command->add_option("--target-dir", options->targetDir,
                      "Fit every mesh in this folder, one expression each, named by its file");
  command->add_flag("--morph-targets", options->morphTargets,
                    "Fit each of FILE's morph targets (blend shapes) into a library expression of its name");
  command->add_option("--shapes", options->shapes,
                      "Fit each morph target of this file (a shape set on FILE's mesh: glTF, FBX, ...) likewise");
  command->add_option("--sequence", options->sequence,
                      "Fit the numbered frames of this folder into a clip (frame order: the number ending each name): "
                      "meshes, landmark files (.json) or point files (.csv, .txt)");
  command->add_option("--animation", options->animation,
                      "Fit FILE's morph-weight animation of this name (or --shapes S's: glTF, FBX), sampled at --fps, "
                      "into a clip of its name");
  command->add_option("--fps", options->fps, "The sequence's frame rate")->capture_default_str();
  command
    ->add_option("--smoothness", options->smoothness,
                 "A sequence frame's pull towards the frame before, relative to its displacement")
    ->capture_default_str();
  command
    ->add_option("--key-tolerance", options->keyTolerance,
                 "Keep a clip key where leaving it out would move its curve by more than this share of the "
                 "primitive's range (0: every frame)")
    ->capture_default_str();
  command->add_option("--mask", options->mask,
                      "Fit only the vertices of this tag (weighted by it) or part (the skin, the ears)");
  command->add_option("--name", options->name,
                      "The expression's name (default: the target's file name), or the clip's (default: the folder's)");
  command->add_option("-o,--output", options->output, "Write the document with the fitted expression(s) (.mien)");
  command->add_option("--refine-layer", options->refineLayer,
                      "LAYER (facs, arkit, visemes or a layer file): each shape, named by a unit of the layer, "
                      "becomes that unit's primitives in a refined copy of the layer written to -o OUT.json");
  command->add_option("--report", options->report, "Write the residuals of each shape as CSV");
  command->add_option("--free", options->free, "Fit only these primitives (the others stay at rest); repeatable")
    ->delimiter(',');
  command->add_option("--bound", options->bounds, "NAME=LOW:HIGH: bounds other than the usual range; repeatable");
  command->add_option("--neutral", options->neutral, "The pull towards rest, relative to the target's displacement")
    ->capture_default_str();
  command->add_option("--l1", options->l1, "An L1 weight for sparse values, relative likewise")->capture_default_str();
  return [command, options] { return command->parsed() ? runAnalyze(*options) : -1; };
}

} // namespace mien::cli
