// The muscle kinds in the project file: each kind round-trips exactly, files without "kind" (all
// written before there were kinds) load as linear and save byte for byte as they were, and bad
// shapes are refused by name with the JSON pointer.

#include "model/document/RigEdits.h"
#include "model/formats/ProjectFile.h"
#include "support/ProjectErrors.h"
#include "support/SyntheticFace.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>

namespace mien::model
{
namespace
{

using Json = nlohmann::ordered_json;
using testing::projectErrorFor;

// The synthetic document with, after its 18 linear muscles, a mouth sphincter (index 18), a
// mirrored pair of eye sphincters (19, 20) and a forehead sheet (21).
Document mixedDocument()
{
  Document doc = testing::makeSyntheticDocument({.targetVertices = 300, .musclePairs = 9, .eyeSegments = 8});
  Muscle mouth;
  mouth.name = "Orbicularis_Oris";
  mouth.kind = MuscleKind::Sphincter;
  mouth.scale = 0.75f;
  mouth.sphincter = {{0, -4.5f, 8}, {1, 0, 0}, {0, -0.3f, 1}, 2.5f, 1.2f, 1.5f, SphincterProfile::Linear};
  Muscle leftEye;
  leftEye.name = "Left_Orbicularis_Oculi";
  leftEye.side = Side::Left;
  leftEye.mirror = "Right_Orbicularis_Oculi";
  leftEye.kind = MuscleKind::Sphincter;
  leftEye.sphincter = {{2.3f, 1.4f, 8.5f}, {1, 0.1f, 0}, {0.3f, 0.1f, 1}, 1.8f, 1.2f, 0.1f, SphincterProfile::Cosine};
  Muscle rightEye = mirroredMuscle(leftEye);
  Muscle brow;
  brow.name = "Frontalis";
  brow.kind = MuscleKind::Sheet;
  brow.sheet = {{0, 7.7f, 5.8f}, {0, -1, 0.4f}, {0, 0.6f, 1}, 6, 4, 2.5f, 1.5f, 2};
  doc.face.rig.muscles.insert(doc.face.rig.muscles.end(), {mouth, leftEye, rightEye, brow});
  return doc;
}

TEST(MuscleKindsFile, EachKindRoundTripsExactly)
{
  const Document doc = mixedDocument();
  const std::string text = projectToText(doc);
  const LoadedProject loaded = parseProject(text, "mixed.mien", ".");
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(loaded.document, doc);
  EXPECT_EQ(projectToText(loaded.document), text);
  const Json j = Json::parse(text);
  const Json& muscles = j["rig"]["muscles"];
  EXPECT_FALSE(muscles[0].contains("kind")) << "a linear muscle is written as before there were kinds";
  EXPECT_EQ(muscles[18]["kind"], "sphincter");
  EXPECT_EQ(muscles[19]["profile"], "cosine");
  EXPECT_EQ(muscles[21]["kind"], "sheet");
  EXPECT_EQ(muscles[21]["falloff_across"], 2);
  EXPECT_FALSE(muscles[18].contains("head")) << "a sphincter writes only its own shape";
}

TEST(MuscleKindsFile, AnExplicitLinearKindIsTheDefault)
{
  const Document doc = mixedDocument();
  Json j = Json::parse(projectToText(doc));
  j["rig"]["muscles"][3]["kind"] = "linear";
  const LoadedProject loaded = parseProject(j.dump(), "explicit.mien", ".");
  EXPECT_EQ(loaded.document, doc);
}

TEST(MuscleKindsFile, BadKindsAndShapesAreRefusedByName)
{
  struct Malformation
  {
    const char* name;
    std::function<void(Json&)> mutate;
    const char* message;
  };
  const auto muscle = [](Json& j, int i) -> Json& { return j["rig"]["muscles"][i]; };
  const std::vector<Malformation> cases{
    {"unknown kind", [&](Json& j) { muscle(j, 18)["kind"] = "circular"; },
     "bad.mien: /rig/muscles/18/kind: expected one of \"linear\", \"sphincter\", \"sheet\", got \"circular\""},
    {"kind not a string", [&](Json& j) { muscle(j, 0)["kind"] = 2; },
     "bad.mien: /rig/muscles/0/kind: expected one of \"linear\", \"sphincter\", \"sheet\", got 2"},
    {"negative semi-axis", [&](Json& j) { muscle(j, 18)["semi_axis_x"] = -1; },
     "bad.mien: /rig/muscles/18/semi_axis_x: expected a semi-axis > 0, got -1"},
    {"zero semi-axis", [&](Json& j) { muscle(j, 19)["semi_axis_y"] = 0; },
     "bad.mien: /rig/muscles/19/semi_axis_y: expected a semi-axis > 0, got 0"},
    {"sphincter without depth", [&](Json& j) { muscle(j, 18)["depth"] = 0; },
     "bad.mien: /rig/muscles/18/depth: expected a depth > 0, got 0"},
    {"axis along the normal",
     [&](Json& j) {
       muscle(j, 18)["axis"] = Json::array({0, -0.6, 2});
     },
     "bad.mien: /rig/muscles/18/axis: expected a direction not along the normal"},
    {"zero normal",
     [&](Json& j) {
       muscle(j, 18)["normal"] = Json::array({0, 0, 0});
     },
     "bad.mien: /rig/muscles/18/normal: expected a non-zero direction"},
    {"bad profile", [&](Json& j) { muscle(j, 18)["profile"] = "square"; },
     "bad.mien: /rig/muscles/18/profile: expected one of \"linear\", \"cosine\", got \"square\""},
    {"a linear field on a sphincter",
     [&](Json& j) {
       muscle(j, 18)["head"] = Json::array({0, 0, 1});
     },
     "bad.mien: /rig/muscles/18/head: unknown field (expected one of: name, kind, side, mirror, centre, axis, "},
    {"sphincter without its centre", [&](Json& j) { muscle(j, 18).erase("centre"); },
     "bad.mien: /rig/muscles/18/centre: missing"},
    {"zero-width sheet", [&](Json& j) { muscle(j, 21)["width"] = 0; },
     "bad.mien: /rig/muscles/21/width: expected a width > 0, got 0"},
    {"negative length", [&](Json& j) { muscle(j, 21)["length"] = -4; },
     "bad.mien: /rig/muscles/21/length: expected a length > 0, got -4"},
    {"zero fibre",
     [&](Json& j) {
       muscle(j, 21)["fibre"] = Json::array({0, 0, 0});
     },
     "bad.mien: /rig/muscles/21/fibre: expected a non-zero direction"},
    {"fall-off past the end", [&](Json& j) { muscle(j, 21)["falloff_along"] = 5; },
     "bad.mien: /rig/muscles/21/falloff_along: expected a distance in [0, length], got 5"},
    {"fall-off past the side", [&](Json& j) { muscle(j, 21)["falloff_across"] = 3.5; },
     "bad.mien: /rig/muscles/21/falloff_across: expected a distance in [0, width / 2], got 3.5"},
    {"beyond the limit", [&](Json& j) { muscle(j, 21)["width"] = 1e31; },
     "bad.mien: /rig/muscles/21/width: expected a number of at most 1e30 in magnitude, got 1e+31"},
    {"a sheet with a sphincter's field", [&](Json& j) { muscle(j, 21)["semi_axis_x"] = 1; },
     "bad.mien: /rig/muscles/21/semi_axis_x: unknown field (expected one of: name, kind, side, mirror, origin, "},
  };
  const std::string valid = projectToText(mixedDocument());
  ASSERT_EQ(projectErrorFor(valid), "no error");
  for (const Malformation& c : cases)
  {
    Json j = Json::parse(valid);
    c.mutate(j);
    const std::string error = projectErrorFor(j.dump());
    EXPECT_EQ(error.rfind(c.message, 0), 0u) << c.name << ":\n  got      " << error << "\n  expected " << c.message;
  }
}

} // namespace
} // namespace mien::model
