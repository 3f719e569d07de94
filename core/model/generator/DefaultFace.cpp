#include "model/generator/DefaultFace.h"

#include "model/formats/ProjectFile.h"

#include <stdexcept>

namespace mien::model
{
namespace
{

Curve keyed(std::initializer_list<std::pair<double, double>> keys)
{
  Curve curve;
  for (const auto& [t, v] : keys)
  {
    curve.insertKey({t, v, Interpolation::Bezier, HandleType::AutoClamped, 0, 0});
  }
  return curve;
}

} // namespace

Document defaultDocument(const HeadParameters& parameters)
{
  Document doc;
  doc.face = generateHead(parameters);
  std::vector<std::string> warnings;
  doc.library = parseLibrary(defaultLibraryJson(), "default-expressions.json", doc.buildPrimitives(), warnings);
  if (!warnings.empty())
  {
    // The shipped library names primitives the generated rig lacks: a build-time mistake.
    throw std::logic_error(warnings.front());
  }
  Clip talk;
  talk.name = "Talk";
  talk.fps = 30;
  talk.curves["jaw"] = keyed({{0.0, 0}, {0.2, 12}, {0.35, 3}, {0.55, 15}, {0.75, 2}, {1.0, 0}});
  talk.curves["Left_Zygomatic_Major"] = keyed({{0.0, 0}, {0.5, 0.6}, {1.0, 0}});
  talk.curves["Right_Zygomatic_Major"] = keyed({{0.0, 0}, {0.5, 0.6}, {1.0, 0}});
  doc.clips.push_back(std::move(talk));
  Clip blink;
  blink.name = "Blink";
  blink.fps = 30;
  blink.curves["left_eyelid"] = keyed({{0.0, 0}, {0.1, 47}, {0.25, 0}});
  blink.curves["right_eyelid"] = keyed({{0.0, 0}, {0.1, 47}, {0.25, 0}});
  doc.clips.push_back(std::move(blink));
  return doc;
}

} // namespace mien::model
