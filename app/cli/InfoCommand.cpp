#include "cli/Commands.h"

#include "cli/InputOptions.h"
#include "model/mesh/MeshChecks.h"
#include "model/pose/PoseEvaluator.h"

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

// Each muscle in the rig's order (the order they act in) with its kind, side, partner and the
// primitive that contracts it (its index in the primitive values, and its name).
void printMuscles(const model::Rig& rig, const model::PrimitiveSet& set)
{
  std::cout << "\n"
            << "muscle                           kind       side    mirror                           primitive\n";
  for (size_t i = 0; i < rig.muscles.size(); ++i)
  {
    const model::Muscle& m = rig.muscles[i];
    const int primitive = set.layout().ofMuscle(static_cast<int>(i));
    std::printf("  %-30s %-10s %-7s %-32s %d %s\n", m.name.c_str(), model::muscleKindName(m.kind),
                model::sideName(m.side), m.mirror.empty() ? "-" : m.mirror.c_str(), primitive,
                set[primitive].name.c_str());
  }
}

// At rest and in each library expression: how many triangle pairs pass through each other, and
// where the first ones are (their centres), so a modeller can find them.
void printSelfIntersections(const model::Document& doc)
{
  const model::PrimitiveSet set = doc.buildPrimitives();
  model::PoseEvaluator evaluator(doc.face);
  model::PosedFace posed;
  const auto report = [&](const std::string& name, const Eigen::Matrix3Xf& positions) {
    const auto pairs = model::selfIntersections(positions, doc.face.mesh.triangles(), 1000);
    std::cout << "  " << name << ": " << pairs.size() << (pairs.size() >= 1000 ? "+" : "")
              << " intersecting triangle pairs\n";
    for (size_t i = 0; i < pairs.size() && i < 3; ++i)
    {
      const auto centre = [&](int t) {
        const auto tri = doc.face.mesh.triangles().col(t);
        return Eigen::Vector3f((positions.col(tri[0]) + positions.col(tri[1]) + positions.col(tri[2])) / 3.0f);
      };
      const Eigen::Vector3f a = centre(pairs[i].first);
      std::printf("    triangles %d and %d near (%.2f, %.2f, %.2f)\n", pairs[i].first, pairs[i].second,
                  static_cast<double>(a.x()), static_cast<double>(a.y()), static_cast<double>(a.z()));
    }
  };
  std::cout << "\nself-intersections\n";
  report("rest", doc.face.mesh.restPositions());
  for (const model::Expression& e : doc.library.expressions())
  {
    evaluator.evaluate(model::toValues(e, set), posed);
    report(e.name, posed.positions);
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
