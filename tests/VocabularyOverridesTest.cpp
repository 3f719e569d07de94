// A project's own layer weights (Document::vocabularies): they replace the built-in units'
// weights, layers built on an edited one follow it, the readout reads through them, and the
// project file keeps them (absent when there are none) and refuses bad ones by field.

#include "model/base/FileFormatError.h"
#include "model/formats/ProjectFile.h"
#include "model/generator/DefaultFace.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <gtest/gtest.h>

namespace mien::model
{
namespace
{

using Json = nlohmann::ordered_json;

const Document& face()
{
  static const Document doc = defaultDocument();
  return doc;
}

const PrimitiveSet& primitives()
{
  static const PrimitiveSet set = face().buildPrimitives();
  return set;
}

NamedWeights weightsOf(const Vocabularies& layers, const std::string& layer, const std::string& unit)
{
  const Vocabulary& v = *layers.find(layer);
  return namedWeights(v[*v.find(unit)], primitives());
}

std::string overrideError(const VocabularyOverrides& overrides)
{
  try
  {
    projectVocabularies(primitives(), overrides, nullptr, "face.mien");
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

TEST(VocabularyOverrides, AnOverrideReplacesTheUnitsWeightsAndTheLayersBuiltOnItFollow)
{
  const Vocabularies builtIn = builtInVocabularies(primitives());
  EXPECT_EQ(weightsOf(builtIn, "facs", "AU12L"), (NamedWeights{{"Left_Zygomatic_Major", 1.3f}}));

  const VocabularyOverrides overrides =
    VocabularyOverrides{}.with("facs", "AU12L", {{"Left_Zygomatic_Major", 0.9f}, {"Left_Risorius", 0.2f}});
  const Vocabularies edited = projectVocabularies(primitives(), overrides);
  EXPECT_EQ(weightsOf(edited, "facs", "AU12L"),
            (NamedWeights{{"Left_Risorius", 0.2f}, {"Left_Zygomatic_Major", 0.9f}}));
  EXPECT_EQ(weightsOf(edited, "facs", "AU12"), weightsOf(builtIn, "facs", "AU12")) << "the other units are as built";
  // ARKit's mouthSmileLeft is AU12L at 1: it follows the edited unit.
  EXPECT_EQ(weightsOf(edited, "arkit", "mouthSmileLeft"), weightsOf(edited, "facs", "AU12L"));

  // An overridden ARKit shape keeps its own weights, whatever FACS says.
  const VocabularyOverrides both = overrides.with("arkit", "mouthSmileLeft", {{"Left_Zygomatic_Major", 2.0f}});
  EXPECT_EQ(weightsOf(projectVocabularies(primitives(), both), "arkit", "mouthSmileLeft"),
            (NamedWeights{{"Left_Zygomatic_Major", 2.0f}}));
  // Removing every primitive leaves a unit that moves nothing; `without` brings the built-in back.
  const VocabularyOverrides emptied = VocabularyOverrides{}.with("facs", "AU6", {});
  EXPECT_TRUE(weightsOf(projectVocabularies(primitives(), emptied), "facs", "AU6").empty());
  EXPECT_TRUE(emptied.without("facs", "AU6").empty());
}

TEST(VocabularyOverrides, TheReadoutAndEvaluationUseTheProjectsWeights)
{
  const VocabularyOverrides overrides = VocabularyOverrides{}.with("facs", "AU26", {{"jaw", 20.0f}});
  const Vocabularies layers = projectVocabularies(primitives(), overrides);
  const Vocabulary& facs = *layers.find("facs");
  const PrimitiveValues pose = facs.evaluate({{"AU26", 0.5f}}, primitives().defaults());
  EXPECT_FLOAT_EQ(pose[static_cast<size_t>(*primitives().find("jaw"))], 10.0f);
  EXPECT_EQ(facs.describe(facs.readout(pose)), "AU26");
}

TEST(VocabularyOverrides, BadOverridesAreRefusedByField)
{
  EXPECT_EQ(overrideError(VocabularyOverrides{}.with("klingon", "AU1", {{"jaw", 1.0f}})),
            "face.mien: /vocabularies/klingon: no built-in layer \"klingon\" (facs, arkit, visemes)");
  EXPECT_EQ(overrideError(VocabularyOverrides{}.with("facs", "AU99", {{"jaw", 1.0f}})),
            "face.mien: /vocabularies/facs/AU99: no unit named \"AU99\" in the layer \"facs\"");
  EXPECT_EQ(overrideError(VocabularyOverrides{}.with("arkit", "tongueOut", {{"jaw", 1.0f}})),
            "face.mien: /vocabularies/arkit/tongueOut: \"tongueOut\" is unsupported in \"arkit\" (the default face "
            "has no tongue): it has no weights to change");
  // A primitive the face lacks (a muscle deleted since) is left out, and said so when asked.
  std::vector<std::string> missing;
  const Vocabularies layers =
    projectVocabularies(primitives(), VocabularyOverrides{}.with("facs", "AU6", {{"Old_Muscle", 1.0f}, {"jaw", 2.0f}}),
                        &missing, "face.mien");
  EXPECT_EQ(weightsOf(layers, "facs", "AU6"), (NamedWeights{{"jaw", 2.0f}}));
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("/vocabularies/facs/AU6/Old_Muscle"), std::string::npos);
}

std::string projectError(const Json& j)
{
  try
  {
    parseProject(j.dump(), "bad.mien", ".");
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

TEST(VocabularyOverrides, TheProjectFileKeepsThemAndOmitsThemWhenThereAreNone)
{
  Document doc = face();
  const std::string plain = projectToText(doc);
  EXPECT_EQ(plain.find("\"vocabularies\""), std::string::npos) << "no overrides, no field";

  doc.vocabularies = VocabularyOverrides{}
                       .with("facs", "AU12L", {{"Left_Zygomatic_Major", 0.9f}, {"Left_Risorius", 0.25f}})
                       .with("arkit", "jawOpen", {{"jaw", 21.5f}});
  const std::string first = projectToText(doc);
  const Json j = Json::parse(first);
  ASSERT_TRUE(j.contains("vocabularies"));
  EXPECT_EQ(j["vocabularies"]["facs"]["AU12L"]["Left_Risorius"], 0.25);
  const LoadedProject loaded = parseProject(first, "face.mien", ".");
  EXPECT_TRUE(loaded.warnings.empty());
  EXPECT_EQ(loaded.document.vocabularies, doc.vocabularies);
  EXPECT_EQ(projectToText(loaded.document), first);
}

TEST(VocabularyOverrides, ABadVocabulariesFieldIsRefusedByField)
{
  Json j = Json::parse(projectToText(face()));
  j["vocabularies"] = Json::array();
  EXPECT_EQ(projectError(j), "bad.mien: /vocabularies: expected an object of layer name -> units, got an array of 0");
  j["vocabularies"] = Json{{"facs", Json{{"AU12", Json{{"jaw", "open"}}}}}};
  EXPECT_EQ(projectError(j), "bad.mien: /vocabularies/facs/AU12/jaw: expected a number, got \"open\"");
  j["vocabularies"] = Json{{"facs", Json{{"AU12", Json{{"jaw", 5000}}}}}};
  EXPECT_EQ(projectError(j).rfind("bad.mien: /vocabularies/facs/AU12/jaw: expected a number in", 0), 0u);
  j["vocabularies"] = Json{{"facs", Json{{"AU99", Json{{"jaw", 1}}}}}};
  EXPECT_EQ(projectError(j), "bad.mien: /vocabularies/facs/AU99: no unit named \"AU99\" in the layer \"facs\"");
  j["vocabularies"] = Json{{"arkit", Json{{"cheekPuff", Json{{"jaw", 1}}}}}};
  EXPECT_EQ(projectError(j).rfind("bad.mien: /vocabularies/arkit/cheekPuff: \"cheekPuff\" is unsupported", 0), 0u);
  j["vocabularies"] = Json{{"facs", Json::object()}};
  EXPECT_EQ(projectError(j).rfind("bad.mien: /vocabularies/facs: expected an object of unit name", 0), 0u);
  // A primitive the rig lacks is kept with a warning, as an expression's value is.
  j["vocabularies"] = Json{{"facs", Json{{"AU12", Json{{"Old_Muscle", 1}}}}}};
  const LoadedProject loaded = parseProject(j.dump(), "face.mien", ".");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("/vocabularies/facs/AU12/Old_Muscle"), std::string::npos);
  EXPECT_FLOAT_EQ(loaded.document.vocabularies.find("facs", "AU12")->at("Old_Muscle"), 1.0f);
}

} // namespace
} // namespace mien::model
