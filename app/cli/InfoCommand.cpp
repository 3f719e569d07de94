#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "model/document/IntersectionCheck.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace mien::cli
{

namespace
{

struct InfoOptions
{
  InputOptions input;
  bool primitives = false;
  bool muscles = false;
  bool check = false;
};

void printPrimitives(const model::PrimitiveSet& set)
{
  std::cout << "\n"
            << "primitive                          group    unit          usual range\n";
  for (const model::PrimitiveInfo& p : set.all())
  {
    std::printf("  %-32s %-8s %-12s  [%g, %g]\n", p.name.c_str(), p.group.c_str(), p.unit.c_str(),
                static_cast<double>(p.usualMin), static_cast<double>(p.usualMax));
  }
}

// A linear muscle's eases of Waters' kinks (Muscle::edgeSoftness, endSoftness, tailSoftness), "-" for none.
std::string easesOf(const model::Muscle& m)
{
  char text[64] = "-";
  if (m.kind == model::MuscleKind::Linear &&
      (m.edgeSoftness != 0.0f || m.endSoftness != 0.0f || m.tailSoftness != 0.0f))
  {
    std::snprintf(text, sizeof text, "edge %-4g end %-4g tail %-4g", static_cast<double>(m.edgeSoftness),
                  static_cast<double>(m.endSoftness), static_cast<double>(m.tailSoftness));
  }
  return text;
}

// Each muscle in the rig's order (the order they act in) with its kind, side, partner, the eases
// of a linear one's edge, end and tail, and the primitive that contracts it (its index in the primitive
// values, and its name).
void printMuscles(const model::Rig& rig, const model::PrimitiveSet& set)
{
  std::cout
    << "\n"
    << "muscle                           kind       side    mirror                           soft edge, end, tail        "
       "primitive\n";
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    const model::Muscle& m = rig.muscles[i];
    const int primitive = set.layout().ofMuscle(static_cast<int>(i));
    std::printf("  %-30s %-10s %-7s %-32s %-27s %d %s\n", m.name.c_str(), model::muscleKindName(m.kind),
                model::sideName(m.side), m.mirror.empty() ? "-" : m.mirror.c_str(), easesOf(m).c_str(), primitive,
                set[primitive].name.c_str());
  }
}

// At rest and in each library expression: how many triangle pairs pass through each other (a
// pose: those it adds to the rest's, which are the file's own), by the parts they join, and
// where the first ones are (their centres), so a modeller can find them.
void printSelfIntersections(const model::Document& doc)
{
  const model::IntersectionCheck check = model::checkIntersections(doc);
  const auto print = [&](const model::PoseIntersections& pose, const char* what) {
    std::cout << "  " << pose.pose << ": " << pose.pairs.size() << (pose.truncated ? "+" : "") << what;
    const bool atRest = &pose == &check.rest;
    const bool split = !atRest && (pose.inHiddenParts > 0 || pose.inFileCrossings > 0);
    if (split)
    {
      std::cout << ": " << pose.fresh() << " crossing what was clear at rest (" << pose.inHiddenParts
                << " with a hidden part, not drawn; " << pose.inFileCrossings
                << " where what crosses in the file itself moves: triangles that cross at rest, or pieces that pass "
                   "through each other at rest)";
    }
    else if (atRest && pose.inHiddenParts > 0)
    {
      std::cout << ", " << pose.drawn() << " between parts that are drawn (" << pose.inHiddenParts
                << " with a hidden part, not drawn)";
    }
    std::cout << '\n';
    // A pose's fresh crossings by part, when it has others; else all of them.
    const std::vector<model::PartPairCount>& parts = split ? pose.freshByParts : pose.byParts;
    for (size_t i = 0; i < parts.size() && i < 6; ++i)
    {
      const model::PartPairCount& c = parts[i];
      std::cout << "    " << c.first << (c.first == c.second ? " within itself" : " x " + c.second) << ": " << c.pairs
                << '\n';
    }
    for (size_t i = 0; i < pose.firstCentres.size(); ++i)
    {
      const Eigen::Vector3f& a = pose.firstCentres[i];
      std::printf("    triangles %d and %d near (%.2f, %.2f, %.2f)\n", pose.pairs[i].first, pose.pairs[i].second,
                  static_cast<double>(a.x()), static_cast<double>(a.y()), static_cast<double>(a.z()));
    }
  };
  std::cout << "\nself-intersections\n";
  print(check.rest, check.rest.pairs.empty()
                      ? " intersecting triangle pairs"
                      : " intersecting triangle pairs in the file itself (each pose below: the pairs it adds)");
  for (const model::PoseIntersections& pose : check.expressions)
  {
    print(pose, check.rest.pairs.empty() ? " intersecting triangle pairs" : " new intersecting triangle pairs");
  }
}

int runInfo(const InfoOptions& options)
{
  const model::LoadedProject loaded = options.input.load();
  const model::Document& doc = loaded.document;
  const model::Face& face = doc.face;
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  std::cout << (options.input.file.empty() ? std::string("default face") : options.input.file) << '\n';
  std::cout << "  vertices     " << face.mesh.vertexCount() << '\n';
  std::cout << "  triangles    " << face.mesh.triangleCount() << '\n';
  std::cout << "  eyes         left " << face.leftEye.vertexCount() << " vertices, right "
            << face.rightEye.vertexCount() << " vertices\n";
  std::cout << "  muscles      " << face.rig.muscles.size() << '\n';
  if (!face.rig.wrinkles.empty()) // a face without says nothing, as before there were wrinkles
  {
    std::cout << "  wrinkles     " << face.rig.wrinkles.size() << '\n';
  }
  std::cout << "  tags         " << face.tags.tags().size();
  for (const model::Tag& tag : face.tags.tags())
  {
    std::cout << (tag.name == face.tags.tags().front().name ? " (" : ", ") << tag.name << ' ' << tag.vertices.size();
  }
  std::cout << (face.tags.tags().empty() ? "" : ")") << '\n';
  std::cout << "  primitives   " << primitives.size() << '\n';
  std::cout << "  expressions  " << doc.library.size() << '\n';
  std::cout << "  clips        " << doc.clips.size() << '\n';
  std::cout << "  morph targets " << face.morphTargets.size() << '\n';
  if (options.muscles)
  {
    printMuscles(face.rig, primitives);
  }
  if (options.primitives)
  {
    printPrimitives(primitives);
  }
  if (options.check)
  {
    printSelfIntersections(doc);
  }
  return 0;
}

} // namespace

Runner addInfoCommand(CLI::App& app)
{
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand("info", "Print what a project holds (counts of vertices, "
                                                 "triangles, muscles, tags, primitives, ...)");
  options->input.addTo(*command);
  command->add_flag("--primitives,-p", options->primitives, "Also list every primitive");
  command->add_flag("--muscles,-m", options->muscles,
                    "Also list every muscle in the rig's order: kind, side, mirror and its primitive");
  command->add_flag("--check", options->check,
                    "Also check the skin for self-intersections, at rest and in each library expression");
  return [command, options]() { return command->parsed() ? runInfo(*options) : -1; };
}

} // namespace mien::cli
