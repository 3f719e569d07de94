// LayerRefinement (model/vocabulary/LayerRefinement.h): a layer's units replaced by fitted poses,
// the rest of the file kept line for line, the result read by the layer reader, and the units
// that cannot be refined refused by name.

#include "model/vocabulary/LayerRefinement.h"
#include "model/base/FileFormatError.h"
#include "model/base/JsonReader.h"
#include "model/generator/DefaultFace.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <gtest/gtest.h>

#include <sstream>

namespace mien::model
{
namespace
{

class LayerRefinementTest : public ::testing::Test
{
protected:
  const PrimitiveSet primitives_ = defaultDocument({.triangles = 2000}).buildPrimitives();
  const Vocabularies builtIn_ = builtInVocabularies(primitives_);
  const Vocabulary* facs_ = builtIn_.find("facs");
};

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
  {
    out.push_back(line);
  }
  return out;
}

TEST_F(LayerRefinementTest, TheResourcesLayoutIsKept)
{
  EXPECT_EQ(layerText(parseJsonText(arkitVocabularyJson(), "arkit.json")), arkitVocabularyJson());
}

TEST_F(LayerRefinementTest, ARefinedUnitIsItsPosesChangeFromRestAndTheRestStays)
{
  const LayerRefinement refinement(arkitVocabularyJson(), "arkit.json", primitives_, facs_);
  PrimitiveValues pose = primitives_.defaults();
  pose[static_cast<std::size_t>(primitives_.find("jaw").value())] = 12.5f;
  pose[static_cast<std::size_t>(primitives_.find("Left_Zygomatic_Major").value())] = 0.25f;
  pose[static_cast<std::size_t>(primitives_.find("Right_Zygomatic_Major").value())] = 1e-5f; // below keepShare
  const std::string text = refinement.refined({{"jawOpen", pose}}, "Refined.", "out.json");
  const Vocabulary refined = parseVocabulary(text, "out.json", primitives_, facs_);
  const VocabularyUnit& jawOpen = refined[refined.find("jawOpen").value()];
  ASSERT_EQ(jawOpen.weights.size(), 2u);
  EXPECT_EQ(primitives_[jawOpen.weights[0].primitive].name, "Left_Zygomatic_Major");
  EXPECT_FLOAT_EQ(jawOpen.weights[0].weight, 0.25f);
  EXPECT_EQ(primitives_[jawOpen.weights[1].primitive].name, "jaw");
  EXPECT_FLOAT_EQ(jawOpen.weights[1].weight, 12.5f);
  // Every line but the description's and jawOpen's is the built-in file's.
  const std::vector<std::string> before = lines(arkitVocabularyJson());
  const std::vector<std::string> after = lines(text);
  ASSERT_EQ(before.size(), after.size());
  int changed = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    changed += before[i] != after[i] ? 1 : 0;
  }
  EXPECT_EQ(changed, 2);
  EXPECT_NE(text.find(R"({"name": "jawOpen", "primitives": {"Left_Zygomatic_Major": 0.25, "jaw": 12.5}})"),
            std::string::npos);
  EXPECT_NE(text.find("Refined.\""), std::string::npos);
}

TEST_F(LayerRefinementTest, UnitsThatCannotBeRefinedAreRefusedByName)
{
  const LayerRefinement arkit(arkitVocabularyJson(), "arkit.json", primitives_, facs_);
  std::string why;
  EXPECT_FALSE(arkit.refinable("tongueOut", why));
  EXPECT_EQ(why, "the default face has no tongue");
  EXPECT_TRUE(arkit.refinable("eyeBlinkLeft", why));
  try
  {
    arkit.refinable("eyeBlink", why);
    ADD_FAILURE() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind("eyeBlink: not a unit of the layer \"arkit\" (its units: eyeBlinkLeft, ", 0),
              0u)
      << e.what();
  }
  const LayerRefinement facs(facsVocabularyJson(), "facs.json", primitives_);
  EXPECT_THROW(facs.refinable("AU12", why), std::invalid_argument);  // it has sides
  EXPECT_THROW(facs.refinable("AU12L", why), std::invalid_argument); // a side
  // The rest pose refines nothing; a pose of another face's size is a mistake.
  EXPECT_THROW(arkit.refined({{"jawOpen", primitives_.defaults()}}, "", "out.json"), std::invalid_argument);
  EXPECT_THROW(arkit.refined({{"jawOpen", {1.0f}}}, "", "out.json"), std::invalid_argument);
  // An unsupported unit is left as it is.
  PrimitiveValues pose = primitives_.defaults();
  pose[0] += 1;
  EXPECT_EQ(arkit.refined({{"tongueOut", pose}}, "", "out.json"), arkitVocabularyJson());
  // A damaged layer is refused as the reader refuses it.
  EXPECT_THROW(LayerRefinement("{}", "bad.json", primitives_), FileFormatError);
}

} // namespace
} // namespace mien::model
