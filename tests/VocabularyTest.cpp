// The vocabulary layers (resources/vocabularies): every unit names real primitives of the default
// face, the sides mirror, ARKit's 52 names are Apple's, the units move the face as their names say,
// the readout finds the units a pose was made of, bad files are refused by field, and a take
// becomes a clip within the stated tolerance.

#include "model/base/FileFormatError.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "model/vocabulary/DefaultVocabularies.h"
#include "model/vocabulary/Take.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace mien::model
{
namespace
{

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

const Vocabularies& layers()
{
  static const Vocabularies all = builtInVocabularies(primitives());
  return all;
}

const Vocabulary& layer(const std::string& name)
{
  const Vocabulary* found = layers().find(name);
  EXPECT_NE(found, nullptr) << name;
  return *found;
}

std::string errorOf(const std::string& text, const Vocabulary* base = nullptr)
{
  try
  {
    parseVocabulary(text, "bad.json", primitives(), base);
  }
  catch (const FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

TEST(Vocabulary, TheShippedLayersNameOnlyTheDefaultFacesPrimitives)
{
  // builtInVocabularies refuses an unknown name: reaching here means every name is real.
  ASSERT_EQ(layers().layers.size(), 3u);
  for (const Vocabulary& l : layers().layers)
  {
    for (const VocabularyUnit& unit : l.units())
    {
      EXPECT_TRUE(!unit.supported() || !unit.weights.empty() || unit.name == "sil") << l.name() << " " << unit.name;
      for (const UnitWeight& w : unit.weights)
      {
        EXPECT_GE(w.primitive, 0);
        EXPECT_LT(w.primitive, primitives().size());
      }
    }
  }
}

TEST(Vocabulary, FacsHasTheActionUnitsTheIssueAsksFor)
{
  const Vocabulary& facs = layer("facs");
  for (const int au : {1, 2, 4, 5, 6, 7, 9, 10, 12, 14, 15, 16, 17, 20, 23, 24, 25, 26, 27, 43, 45})
  {
    const auto unit = facs.find("AU" + std::to_string(au));
    ASSERT_TRUE(unit) << au;
    EXPECT_TRUE(facs[*unit].supported());
    EXPECT_FALSE(facs[*unit].muscles.empty()) << au;
    EXPECT_FALSE(facs[*unit].label.empty()) << au;
  }
}

TEST(Vocabulary, EachSideIsTheMirrorOfTheOther)
{
  const Vocabulary& facs = layer("facs");
  int pairs = 0;
  for (const VocabularyUnit& unit : facs.units())
  {
    if (unit.side != UnitSide::Left)
    {
      continue;
    }
    const auto right = facs.find(unit.bilateral + "R");
    ASSERT_TRUE(right) << unit.name;
    std::map<int, float> mirrored;
    for (const UnitWeight& w : unit.weights)
    {
      const PrimitiveInfo& info = primitives()[w.primitive];
      EXPECT_NE(info.mirror, info.name) << unit.name << ": a side's unit moves " << info.name
                                        << ", a centred primitive";
      mirrored[*primitives().find(info.mirror)] = w.weight * info.mirrorSign;
    }
    std::map<int, float> actual;
    for (const UnitWeight& w : facs[*right].weights)
    {
      actual[w.primitive] = w.weight;
    }
    EXPECT_EQ(mirrored, actual) << unit.name;
    // The two sides together are the bilateral unit.
    const auto both = facs.find(unit.bilateral);
    ASSERT_TRUE(both);
    std::map<int, float> sum = actual;
    for (const UnitWeight& w : unit.weights)
    {
      sum[w.primitive] += w.weight;
    }
    std::map<int, float> bilateral;
    for (const UnitWeight& w : facs[*both].weights)
    {
      bilateral[w.primitive] = w.weight;
    }
    EXPECT_EQ(sum, bilateral) << unit.bilateral;
    ++pairs;
  }
  EXPECT_GE(pairs, 15);
}

TEST(Vocabulary, ArkitHasApplesFiftyTwoNames)
{
  const std::set<std::string> apple{"eyeBlinkLeft",      "eyeLookDownLeft",    "eyeLookInLeft",
                                    "eyeLookOutLeft",    "eyeLookUpLeft",      "eyeSquintLeft",
                                    "eyeWideLeft",       "eyeBlinkRight",      "eyeLookDownRight",
                                    "eyeLookInRight",    "eyeLookOutRight",    "eyeLookUpRight",
                                    "eyeSquintRight",    "eyeWideRight",       "jawForward",
                                    "jawLeft",           "jawRight",           "jawOpen",
                                    "mouthClose",        "mouthFunnel",        "mouthPucker",
                                    "mouthLeft",         "mouthRight",         "mouthSmileLeft",
                                    "mouthSmileRight",   "mouthFrownLeft",     "mouthFrownRight",
                                    "mouthDimpleLeft",   "mouthDimpleRight",   "mouthStretchLeft",
                                    "mouthStretchRight", "mouthRollLower",     "mouthRollUpper",
                                    "mouthShrugLower",   "mouthShrugUpper",    "mouthPressLeft",
                                    "mouthPressRight",   "mouthLowerDownLeft", "mouthLowerDownRight",
                                    "mouthUpperUpLeft",  "mouthUpperUpRight",  "browDownLeft",
                                    "browDownRight",     "browInnerUp",        "browOuterUpLeft",
                                    "browOuterUpRight",  "cheekPuff",          "cheekSquintLeft",
                                    "cheekSquintRight",  "noseSneerLeft",      "noseSneerRight",
                                    "tongueOut"};
  ASSERT_EQ(apple.size(), 52u);
  const Vocabulary& arkit = layer("arkit");
  std::set<std::string> names;
  for (const VocabularyUnit& unit : arkit.units())
  {
    names.insert(unit.name);
  }
  EXPECT_EQ(names, apple);
  EXPECT_EQ(arkit.size(), 52);
  for (const char* unsupported : {"tongueOut", "cheekPuff", "jawForward"})
  {
    EXPECT_FALSE(arkit[*arkit.find(unsupported)].supported()) << unsupported;
  }
  // Left is the subject's left, as the rig's Left_ primitives are: no swap.
  const VocabularyUnit& smile = arkit[*arkit.find("mouthSmileLeft")];
  ASSERT_EQ(smile.weights.size(), 1u);
  EXPECT_EQ(primitives()[smile.weights[0].primitive].name, "Left_Zygomatic_Major");
}

// The rest vertex nearest a muscle's insertion: the point its name says it moves.
int vertexNearHeadOf(const std::string& muscle)
{
  const Rig& rig = face().face.rig;
  const Eigen::Vector3f head = rig.muscles[static_cast<size_t>(rig.findMuscle(muscle))].head;
  const Eigen::Matrix3Xf& rest = face().face.mesh.restPositions();
  Eigen::Index best = 0;
  (rest.colwise() - head).colwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

Eigen::Matrix3Xf posed(const std::map<std::string, float>& units, const std::string& vocabulary = "facs")
{
  PrimitiveValues values = layer(vocabulary).evaluate(units, primitives().defaults());
  PosedFace out;
  PoseEvaluator(face().face).evaluate(values, out);
  return out.positions;
}

TEST(Vocabulary, AU12RaisesTheMouthCornersAndAU15LowersThem)
{
  const int left = vertexNearHeadOf("Left_Zygomatic_Major");
  const int right = vertexNearHeadOf("Right_Zygomatic_Major");
  const Eigen::Matrix3Xf rest = posed({});
  const Eigen::Matrix3Xf smile = posed({{"AU12", 1.0f}});
  EXPECT_GT(smile(1, left) - rest(1, left), 1.0f);
  EXPECT_GT(smile(1, right) - rest(1, right), 1.0f);
  EXPECT_GT(smile(0, left) - rest(0, left), 0.5f); // up and out
  const Eigen::Matrix3Xf frown = posed({{"AU15", 1.0f}});
  EXPECT_LT(frown(1, left) - rest(1, left), -1.0f);
  // One side only: the other corner stays (within a tenth of what the moving one does).
  const Eigen::Matrix3Xf halfSmile = posed({{"AU12L", 1.0f}});
  EXPECT_GT(halfSmile(1, left) - rest(1, left), 1.0f);
  EXPECT_LT(std::fabs(halfSmile(1, right) - rest(1, right)), 0.1f * (halfSmile(1, left) - rest(1, left)));
  // ARKit's mouthSmileLeft is the same corner: the subject's left (+x).
  const Eigen::Matrix3Xf arkitSmile = posed({{"mouthSmileLeft", 1.0f}}, "arkit");
  EXPECT_TRUE(arkitSmile.col(left).isApprox(halfSmile.col(left)));
}

TEST(Vocabulary, AU26OpensTheJawAndAU43ClosesTheEyes)
{
  const PrimitiveValues open = layer("facs").evaluate({{"AU26", 1.0f}}, primitives().defaults());
  EXPECT_FLOAT_EQ(open[static_cast<size_t>(primitives().indexOf(PrimitiveKind::Jaw))], 14.0f);
  const PrimitiveValues closed = layer("facs").evaluate({{"AU43", 1.0f}}, primitives().defaults());
  EXPECT_FLOAT_EQ(closed[static_cast<size_t>(primitives().indexOf(PrimitiveKind::LeftEyelid))], 41.5f);
}

TEST(Vocabulary, ValuesAreClampedToThePrimitivesRanges)
{
  const Vocabulary& facs = layer("facs");
  const PrimitiveValues v = facs.evaluate({{"AU12", 5.0f}, {"AU27", 3.0f}, {"AU5", 4.0f}}, primitives().defaults());
  EXPECT_FLOAT_EQ(v[static_cast<size_t>(*primitives().find("Left_Zygomatic_Major"))], 2.0f);
  EXPECT_FLOAT_EQ(v[static_cast<size_t>(primitives().indexOf(PrimitiveKind::Jaw))], 30.0f);
  // The eyelid's usual range starts at 0; the file widens it so the lid can rise (AU5).
  EXPECT_FLOAT_EQ(v[static_cast<size_t>(primitives().indexOf(PrimitiveKind::LeftEyelid))], -10.0f);
  EXPECT_THROW(facs.evaluate({{"AU99", 1.0f}}, primitives().defaults()), std::invalid_argument);
}

TEST(Vocabulary, TheReadoutSaysWhichUnitsAPoseContains)
{
  const Vocabulary& facs = layer("facs");
  const auto read = [&](const std::map<std::string, float>& units) {
    return facs.describe(facs.readout(facs.evaluate(units, primitives().defaults())));
  };
  EXPECT_EQ(read({}), "neutral");
  EXPECT_EQ(read({{"AU6", 1.0f}, {"AU12", 1.0f}}), "AU6+12");
  EXPECT_EQ(read({{"AU12", 0.5f}}), "AU12");
  EXPECT_EQ(read({{"AU1", 1.0f}, {"AU2", 1.0f}, {"AU26", 1.0f}}), "AU1+2+26");
  EXPECT_EQ(read({{"AU27", 1.0f}}), "AU27");
  EXPECT_EQ(read({{"AU12L", 1.0f}}), "AUL12");
  EXPECT_EQ(read({{"AU4", 1.0f}, {"AU15", 0.8f}, {"AU17", 0.6f}}), "AU4+15+17");
  // A blink is the pose of eyes closed: the readout names AU43.
  EXPECT_EQ(read({{"AU45", 1.0f}}), "AU43");
  const auto activations = facs.readout(facs.evaluate({{"AU12", 0.5f}}, primitives().defaults()));
  ASSERT_EQ(activations.size(), 1u);
  EXPECT_NEAR(activations[0].value, 0.5f, 1e-4f);
  const Vocabulary& arkit = layer("arkit");
  EXPECT_EQ(arkit.describe(arkit.readout(arkit.evaluate({{"jawOpen", 1.0f}}, primitives().defaults()))), "jawOpen");
}

// decompose is the readout before its threshold: the amount of every unit, below 0.1 too (what the
// workstation's unit sliders show).
TEST(Vocabulary, DecomposeGivesEveryUnitsAmountAndTheReadoutThresholdsIt)
{
  const Vocabulary& facs = layer("facs");
  const PrimitiveValues pose = facs.evaluate({{"AU12", 0.6f}, {"AU1", 0.05f}}, primitives().defaults());
  const std::vector<float> amounts = facs.decompose(pose);
  ASSERT_EQ(amounts.size(), static_cast<size_t>(facs.size()));
  EXPECT_NEAR(amounts[static_cast<size_t>(*facs.find("AU12"))], 0.6f, 1e-4f);
  EXPECT_NEAR(amounts[static_cast<size_t>(*facs.find("AU1"))], 0.05f, 1e-4f);
  EXPECT_EQ(amounts[static_cast<size_t>(*facs.find("AU12L"))], 0.0f) << "the bilateral unit explains both sides";
  EXPECT_EQ(facs.describe(facs.readout(pose)), "AU12") << "AU1 at 0.05 is under the threshold";
}

// The action units of a muscle: the units whose weights move its contraction, sides included.
TEST(Vocabulary, UnitsMovingAPrimitiveAreItsActionUnits)
{
  const Vocabulary& facs = layer("facs");
  std::vector<std::string> names;
  for (const int u : facs.unitsMoving(*primitives().find("Left_Zygomatic_Major")))
  {
    names.push_back(facs[u].name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"AU12", "AU12L"}));
  EXPECT_TRUE(facs.unitsMoving(*primitives().find("head_y")).empty());
}

const char* header = R"({"format": "mien-vocabulary", "version": 1, "vocabulary": "test", )";

TEST(Vocabulary, BadFilesAreRefusedByField)
{
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A", "primitives": {"Left_Nose": 1}}]})"),
            "bad.json: /units/0/primitives/Left_Nose: no primitive named \"Left_Nose\" on this face (a muscle's name, "
            "or one of jaw, left_eyelid, right_eyelid, left_eye_x, left_eye_y, right_eye_x, right_eye_y, head_x, "
            "head_y)");
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A", "primitives": {"jaw": "4"}}]})"),
            "bad.json: /units/0/primitives/jaw: expected a number, got \"4\"");
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A"}, {"name": "A"}]})"),
            "bad.json: /units/1/name: a second unit named \"A\"");
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A", "left": {"jaw": 1}}, {"name": "AL"}]})"),
            "bad.json: /units/1/name: a second unit named \"AL\"");
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A", "unsupported": "no", "primitives": {}}]})"),
            "bad.json: /units/0/primitives: an unsupported unit has no weights");
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A", "weight": 1}]})").rfind("bad.json: /units/0", 0),
            0u);
  EXPECT_EQ(errorOf(std::string(header) + R"("units": [{"name": "A", "units": {"AU12": 1}}]})"),
            "bad.json: /units/0/units: units of another vocabulary, but this one names none in \"builds_on\"");
  EXPECT_EQ(errorOf(std::string(header) + R"("builds_on": "facs", "units": [{"name": "A", "units": {"AU99": 1}}]})",
                    &layer("facs")),
            "bad.json: /units/0/units/AU99: no unit named \"AU99\" in \"facs\"");
  EXPECT_EQ(errorOf(std::string(header) + R"("builds_on": "facs", "units": []})"),
            "bad.json: /builds_on: builds on \"facs\", which was not given");
  EXPECT_EQ(errorOf(std::string(header) + R"("ranges": {"jaw": [5, 1]}, "units": []})"),
            "bad.json: /ranges/jaw: expected low < high, got an array of 2");
  EXPECT_EQ(errorOf(R"({"format": "mien", "version": 1, "vocabulary": "x", "units": []})"),
            "bad.json: /format: expected \"mien-vocabulary\", got \"mien\"");
  EXPECT_EQ(errorOf("{").rfind("bad.json: not valid JSON", 0), 0u);
}

TEST(Vocabulary, AnotherFaceLeavesOutWhatItLacks)
{
  Rig rig;
  Muscle m;
  m.name = "Left_Zygomatic_Major";
  rig.muscles.push_back(m);
  std::vector<std::string> missing;
  const Vocabularies few = builtInVocabularies(PrimitiveSet(rig), &missing);
  EXPECT_FALSE(missing.empty());
  const Vocabulary& facs = *few.find("facs");
  ASSERT_EQ(facs[*facs.find("AU12L")].weights.size(), 1u);
  EXPECT_TRUE(facs[*facs.find("AU12R")].weights.empty());
}

TEST(TakeToClip, KeysAreReducedWithinTheToleranceAndTheFrameRateKept)
{
  Take take;
  take.fps = 60;
  TakeChannel smile{"arkit", "mouthSmileLeft", {}};
  TakeChannel jaw{"", "jaw", {}};
  TakeChannel tongue{"arkit", "tongueOut", {}};
  for (int f = 0; f < 240; ++f)
  {
    take.times.push_back(100.0 + f / 60.0);
    smile.values.push_back(0.5f + 0.5f * std::sin(f / 20.0f));
    jaw.values.push_back(f < 120 ? 0.0f : 10.0f);
    tongue.values.push_back(f == 3 ? 1.0f : 0.0f);
  }
  take.channels = {smile, jaw, tongue};
  TakeToClipReport report;
  const Clip clip = takeToClip(take, layers(), primitives(), "take", {}, report);
  EXPECT_EQ(clip.fps, 60);
  ASSERT_EQ(clip.curves.size(), 2u);
  EXPECT_DOUBLE_EQ(clip.startTime(), 0.0);
  EXPECT_NEAR(clip.endTime(), 239 / 60.0, 1e-9);
  EXPECT_EQ(report.samples, 480u);
  EXPECT_LT(report.keys, 80u);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("tongueOut is unsupported"), std::string::npos) << report.warnings[0];
  const Curve& zygomatic = clip.curves.at("Left_Zygomatic_Major");
  const Curve& jawCurve = clip.curves.at("jaw");
  EXPECT_LE(jawCurve.size(), 4u);
  for (int f = 0; f < 240; ++f)
  {
    const double t = f / 60.0;
    EXPECT_NEAR(zygomatic.evaluate(t), 1.3 * smile.values[static_cast<size_t>(f)], 0.005 * 2 + 1e-6) << f;
    EXPECT_NEAR(jawCurve.evaluate(t), jaw.values[static_cast<size_t>(f)], 0.005 * 30 + 1e-6) << f;
  }
  TakeToClipReport every;
  const Clip exact = takeToClip(take, layers(), primitives(), "take", {.tolerance = 0}, every);
  EXPECT_EQ(exact.curves.at("jaw").size(), 240u);
}

} // namespace
} // namespace mien::model
