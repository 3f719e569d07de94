#include "Commands.h"

#include "InputOptions.h"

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
};

void printPrimitives(const PrimitiveSet& set)
{
  std::cout << "\n" << "primitive                          group    unit          usual range\n";
  for (const PrimitiveInfo& p : set.all())
  {
    std::printf("  %-32s %-8s %-12s  [%g, %g]\n", p.name.c_str(), p.group.c_str(), p.unit.c_str(),
                static_cast<double>(p.usualMin), static_cast<double>(p.usualMax));
  }
}

int runInfo(const InfoOptions& options)
{
  const LoadedProject loaded = options.input.load();
  const Document& doc = loaded.document;
  const Face& face = doc.face;
  const PrimitiveSet primitives = doc.primitives();
  std::cout << (options.input.file.empty() ? std::string("default face") : options.input.file) << '\n';
  std::cout << "  vertices     " << face.mesh.vertexCount() << '\n';
  std::cout << "  triangles    " << face.mesh.triangleCount() << '\n';
  std::cout << "  eyes         left " << face.leftEye.vertexCount() << " vertices, right "
            << face.rightEye.vertexCount() << " vertices\n";
  std::cout << "  muscles      " << face.rig.muscles.size() << '\n';
  std::cout << "  tags         " << face.tags.tags().size();
  for (const Tag& tag : face.tags.tags())
  {
    std::cout << (tag.name == face.tags.tags().front().name ? " (" : ", ") << tag.name << ' '
              << tag.vertices.size();
  }
  std::cout << (face.tags.tags().empty() ? "" : ")") << '\n';
  std::cout << "  primitives   " << primitives.size() << '\n';
  std::cout << "  expressions  " << doc.library.size() << '\n';
  std::cout << "  clips        " << doc.clips.size() << '\n';
  std::cout << "  morph targets " << face.morphTargets.size() << '\n';
  if (options.primitives)
  {
    printPrimitives(primitives);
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
  return [command, options]() { return command->parsed() ? runInfo(*options) : -1; };
}

} // namespace mien::cli
