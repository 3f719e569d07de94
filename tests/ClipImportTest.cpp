// The clip importers (plugins/clips), on fixtures we wrote ourselves to the formats' documented
// headers (tests/data/takes/make-fixtures.py): the right importer by content, columns by name
// whatever their case, order or padding, the frame rate kept, lost frames held, lip sync eased
// and closing on P/B/M, and bad files refused naming the file, line and column.

#include "ClipImportFixture.h"
#include "clips/LipSync.h"
#include "model/base/Limits.h"
#include "model/generator/DefaultFace.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

TEST_F(ClipImport, EachTakeIsReadByItsOwnImporter)
{
  EXPECT_EQ(registry_.clipImporterFor(takes / "livelink-smile.csv").name(), "live-link-face");
  EXPECT_EQ(registry_.clipImporterFor(takes / "livelink-variant.csv").name(), "live-link-face");
  EXPECT_EQ(registry_.clipImporterFor(takes / "openface-smile.csv").name(), "openface");
  EXPECT_EQ(registry_.clipImporterFor(takes / "rhubarb-sentence.tsv").name(), "rhubarb-tsv");
  EXPECT_EQ(registry_.clipImporterFor(takes / "rhubarb-sentence.json").name(), "rhubarb-json");
  EXPECT_EQ(registry_.clipImporterFor(takes / "moho-sentence.dat").name(), "moho-switch");
  EXPECT_EQ(registry_.clipImporterFor(takes / "papagayo-sentence.pgo").name(), "papagayo");
  EXPECT_EQ(registry_.clipImporterFor(takes / "rhubarb-sentence.xml").name(), "rhubarb-xml");
  EXPECT_EQ(registry_.clipImporterFor(takes / "pyfeat-smile.csv").name(), "py-feat");
  EXPECT_THROW(registry_.clipImporterFor(write("other.csv", "a,b\n1,2\n")), std::runtime_error);
}

TEST_F(ClipImport, LiveLinkFaceKeepsItsTimecodesAndShapes)
{
  const TakeResult read = readTake(takes / "livelink-smile.csv");
  const model::Take& take = read.take;
  ASSERT_EQ(take.times.size(), 45u);
  EXPECT_EQ(take.fps, 30);
  // 10:23:11:00.368 is 10 h 23 min 11 s and 0.368 of a 30 fps frame.
  EXPECT_NEAR(take.times.front(), 10 * 3600 + 23 * 60 + 11 + 0.368 / 30, 1e-9);
  EXPECT_NEAR(take.times[31], 10 * 3600 + 23 * 60 + 12 + 1.368 / 30, 1e-9);
  EXPECT_EQ(take.channels.size(), 54u); // the 52 shapes, head yaw and pitch
  EXPECT_FLOAT_EQ(channel(take, "mouthSmileLeft").values[22], 0.9f);
  EXPECT_FLOAT_EQ(channel(take, "eyeBlinkRight").values[22], 1.0f);
  EXPECT_NEAR(channel(take, "head_y").values[10], 0.1 * std::sin(1.0) * 180 / M_PI, 1e-3);
  EXPECT_TRUE(read.warnings.empty()) << read.warnings.front();
}

TEST_F(ClipImport, LiveLinkColumnsAreFoundByNameWhateverTheirCaseAndOrder)
{
  const model::Take standard = readTake(takes / "livelink-smile.csv").take;
  const model::Take variant = readTake(takes / "livelink-variant.csv").take;
  // A 30 fps take with a 60 fps timecode (its frame field steps by 2).
  EXPECT_EQ(variant.fps, 30);
  EXPECT_NEAR(variant.times[1] - variant.times[0], 1.0 / 30, 1e-9);
  for (const model::TakeChannel& c : standard.channels)
  {
    if (c.vocabulary == "arkit")
    {
      EXPECT_EQ(channel(variant, c.name).values, c.values) << c.name;
    }
  }
}

TEST_F(ClipImport, LiveLinkCanSwapMouthLeftAndRight)
{
  std::string text = fileText(takes / "livelink-smile.csv");
  // Put something in MouthLeft (column 25: Timecode, BlendShapeCount, then the shapes in the app's order).
  std::istringstream lines(text);
  std::string line, out;
  std::getline(lines, line);
  out += line + "\n";
  while (std::getline(lines, line))
  {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
    {
      cells.push_back(cell);
    }
    cells[24] = "0.5"; // MouthLeft
    for (const std::string& cell : cells)
    {
      out += cell + ",";
    }
    out += "\n";
  }
  const fs::path path = write("mouth.csv", out);
  EXPECT_FLOAT_EQ(channel(readTake(path).take, "mouthLeft").values[0], 0.5f);
  EXPECT_FLOAT_EQ(channel(readTake(path).take, "mouthRight").values[0], 0.0f);
  const model::Take swapped = readTake(path, {{"swap_mouth_left_right", "true"}}).take;
  EXPECT_FLOAT_EQ(channel(swapped, "mouthRight").values[0], 0.5f);
  EXPECT_FLOAT_EQ(channel(swapped, "mouthLeft").values[0], 0.0f);
}

TEST_F(ClipImport, OpenFaceHoldsLostFramesAndScalesIntensities)
{
  const TakeResult read = readTake(takes / "openface-smile.csv");
  const model::Take& take = read.take;
  ASSERT_EQ(take.times.size(), 30u);
  EXPECT_EQ(take.fps, 30);
  const std::vector<float>& au12 = channel(take, "AU12").values;
  EXPECT_NEAR(au12[5], 4.0 * std::sin(M_PI * 5 / 29) / 5, 1e-3);
  // Frame 10 failed and frame 11 was unsure: both hold frame 9.
  EXPECT_EQ(au12[10], au12[9]);
  EXPECT_EQ(au12[11], au12[9]);
  EXPECT_GT(au12[9], 0.5f);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("2 frames held"), std::string::npos) << read.warnings[0];
  // The gaze to the image's right is to the subject's left: both eyes' y, in degrees.
  EXPECT_NEAR(channel(take, "left_eye_y").values[5], 0.1 * std::sin(M_PI * 5 / 29) * 180 / M_PI, 1e-2);
  EXPECT_EQ(channel(take, "right_eye_y").values, channel(take, "left_eye_y").values);
  EXPECT_NEAR(channel(take, "head_x").values[0], 0.05 * 180 / M_PI, 1e-3);
  // Neutral subtraction: each unit's smallest value becomes 0.
  const model::Take neutral = readTake(takes / "openface-smile.csv", {{"neutral", "true"}}).take;
  EXPECT_EQ(*std::min_element(channel(neutral, "AU12").values.begin(), channel(neutral, "AU12").values.end()), 0.0f);
}

TEST_F(ClipImport, PyFeatHoldsFramesWithoutAFace)
{
  const TakeResult read = readTake(takes / "pyfeat-smile.csv");
  const model::Take& take = read.take;
  ASSERT_EQ(take.times.size(), 12u);
  EXPECT_EQ(take.fps, 30);
  EXPECT_DOUBLE_EQ(take.times[3], 0.1);
  const std::vector<float>& au12 = channel(take, "AU12").values;
  EXPECT_NEAR(au12[3], 0.9 * std::sin(M_PI * 3 / 11), 1e-3);
  EXPECT_EQ(au12[4], au12[3]); // no face: held
  EXPECT_EQ(au12[5], au12[3]);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("2 frames without a face held"), std::string::npos) << read.warnings[0];
  EXPECT_THROW(channel(take, "head_x"), std::runtime_error); // the angles only when asked
  EXPECT_FLOAT_EQ(channel(readTake(takes / "pyfeat-smile.csv", {{"head", "true"}}).take, "head_x").values[0], 2.0f);

  std::string text = fileText(takes / "pyfeat-smile.csv");
  text.replace(text.find(",0.169,"), 7, ",lots,");
  const fs::path path = write("bad-pyfeat.csv", text);
  EXPECT_EQ(takeError(path), path.string() + ":3: column 11 (AU06): expected a number, got \"lots\"");
}

// The weights of the visemes at frame f.
TEST_F(ClipImport, RhubarbShapesEaseIntoOneAnother)
{
  const model::Take tsv = readTake(takes / "rhubarb-sentence.tsv").take;
  const model::Take json = readTake(takes / "rhubarb-sentence.json").take;
  EXPECT_EQ(tsv.fps, 30);
  ASSERT_EQ(json.times.size(), 55u); // 0 to 1.80 s at 30 fps
  // Both say the same until the last cue, which the TSV ends at once (its last line is the end).
  for (std::size_t f = 0; f < 48; ++f)
  {
    EXPECT_EQ(weightsAt(tsv, f), weightsAt(json, f)) << f;
  }
  const model::Take xml = readTake(takes / "rhubarb-sentence.xml").take;
  ASSERT_EQ(xml.times.size(), json.times.size());
  for (std::size_t f = 0; f < json.times.size(); ++f)
  {
    EXPECT_EQ(weightsAt(xml, f), weightsAt(json, f)) << f;
  }
  std::size_t overlapping = 0;
  for (std::size_t f = 0; f < json.times.size(); ++f)
  {
    float sum = 0;
    int on = 0;
    for (const auto& [viseme, w] : weightsAt(json, f))
    {
      EXPECT_GE(w, -1e-6f);
      sum += w;
      on += w > 1e-3f ? 1 : 0;
    }
    EXPECT_NEAR(sum, 1.0f, 1e-5f) << f;
    overlapping += on > 1 ? 1 : 0;
  }
  EXPECT_GT(overlapping, 10u); // the shapes overlap as they change, not jump
  // In the middle of "Bob"'s B (A: 0.20 to 0.30 s, frame 7.5) the lips are closed.
  EXPECT_NEAR(weightsAt(json, 7)["PP"], 1.0f, 0.05f);
  EXPECT_NEAR(weightsAt(json, 11)["aa"], 1.0f, 0.05f); // its o (D: 0.30 to 0.45 s)
}

TEST_F(ClipImport, LipSyncClosesTheMouthOnBilabialsAndOpensItOnVowels)
{
  const model::Document doc = model::defaultDocument();
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  const model::Vocabularies layers = model::builtInVocabularies(primitives);
  const model::Take take = readTake(takes / "rhubarb-sentence.json").take;
  model::TakeToClipReport report;
  const model::Clip clip = model::takeToClip(take, layers, primitives, "sentence", {}, report);
  EXPECT_TRUE(report.warnings.empty());
  const model::Curve& jaw = clip.curves.at("jaw");
  // Cue middles: A (P, B, M) closed, D (AA) wide, C (EH) open.
  for (const double closed : {0.25, 0.50, 0.70, 1.05, 1.40, 1.65})
  {
    EXPECT_LT(jaw.evaluate(closed), 0.5) << closed;
    EXPECT_GT(clip.curves.at("Orbicularis_Oris_Marginalis").evaluate(closed), 0.4) << closed;
  }
  for (const double open : {0.375, 1.175, 1.525})
  {
    EXPECT_GT(jaw.evaluate(open), 15) << open;
  }
  EXPECT_GT(jaw.evaluate(0.825), 7); // C
}

TEST_F(ClipImport, MohoSwitchFilesCountFramesInPrestonBlairsShapes)
{
  const model::Take take = readTake(takes / "moho-sentence.dat").take;
  EXPECT_EQ(take.fps, 24);
  EXPECT_DOUBLE_EQ(take.times.front(), 0.0);
  // "6 MBP": from frame 6 (0.208 s, frame index 5) to "8 AI"; closed at its middle, then wide.
  EXPECT_NEAR(weightsAt(take, 6)["PP"], 1.0f, 0.05f);
  EXPECT_NEAR(weightsAt(take, 9)["aa"], 1.0f, 0.05f);
  EXPECT_GT(readTake(takes / "moho-sentence.dat", {{"fps", "30"}}).take.fps, 29);
  // "19 E" (frames 19 to 22, indices 18 to 21) is Preston Blair's E, open and spread, in a file of
  // Preston Blair's names; in a file of Rhubarb's letters E is Rhubarb's, rounded.
  EXPECT_NEAR(weightsAt(take, 20)["E"], 1.0f, 0.05f);
  EXPECT_NEAR(weightsAt(readTake(write("letters.dat", "MohoSwitch1\n1 X\n5 E\n12 A\n")).take, 8)["oh"], 1.0f, 0.05f);

  fs::path path = write("nohead.dat", "1 rest\n5 MBP\n");
  EXPECT_EQ(takeError(path, "moho-switch"), path.string() + ":1: expected the first line to be MohoSwitch1");
  path = write("back.dat", "MohoSwitch1\n1 rest\n5 MBP\n3 AI\n");
  EXPECT_EQ(takeError(path), path.string() + ":4: column 1 (frame): 3 is not after the previous switch's frame 5");
  path = write("shape.dat", "MohoSwitch1\n1 rest\n5 XYZ\n");
  EXPECT_EQ(takeError(path), path.string() +
                               ":3: column 2 (mouth shape): expected one of MBP, etc, E, AI, O, U, WQ, FV, L, rest (or "
                               "A-H, X), got \"XYZ\"");
  path = write("zero.dat", "MohoSwitch1\n0 rest\n");
  EXPECT_EQ(takeError(path), path.string() + ":2: the frame (column 1) 0 out of range (1..100000000)");
}

TEST_F(ClipImport, CoarticulationReachesEveryShapeEvenWhenCuesAreShort)
{
  const model::Take take = lipSyncTake({{0.0, "sil"}, {0.5, "PP"}, {0.54, "aa"}, {1.0, "sil"}}, 1.5, 100, 0.06);
  // The 40 ms closure still closes fully, at its middle (0.52 s: frame 52).
  EXPECT_NEAR(weightsAt(take, 52)["PP"], 1.0f, 1e-5f);
  EXPECT_LT(weightsAt(take, 45)["PP"], 0.1f);
}

TEST_F(ClipImport, BadTakesAreRefusedNamingFileLineAndColumn)
{
  const std::string liveLink = fileText(takes / "livelink-smile.csv");
  const std::size_t secondRow = liveLink.find('\n', liveLink.find('\n') + 1) + 1;
  // A missing column.
  std::string noSmile = liveLink;
  noSmile.replace(noSmile.find("MouthSmileLeft"), 14, "MouthGrinLeft");
  fs::path path = write("nosmile.csv", noSmile);
  EXPECT_EQ(takeError(path), path.string() +
                               ":1: no column MouthSmileLeft (a Live Link Face CSV has Timecode, BlendShapeCount and "
                               "ARKit's 52 shapes; missing: MouthSmileLeft)");
  // A cell that is not a number: line 3, column 3 (EyeBlinkLeft).
  std::string word = liveLink;
  word.replace(word.find(",61,0,", secondRow) + 4, 1, "zero");
  path = write("word.csv", word);
  EXPECT_EQ(takeError(path), path.string() + ":3: column 3 (EyeBlinkLeft): expected a number, got \"zero\"");
  // A number too large to be a shape's value.
  std::string huge = liveLink;
  huge.replace(huge.find(",61,0,", secondRow) + 4, 1, "1e300");
  path = write("huge-cell.csv", huge);
  EXPECT_EQ(takeError(path),
            path.string() + ":3: column 3 (EyeBlinkLeft): expected a number in [-1000, 1000], got \"1e300\"");
  // A timecode going backwards.
  std::string back = liveLink;
  back.replace(back.find("10:23:11:05.368"), 15, "10:23:11:03.368");
  path = write("back.csv", back);
  EXPECT_EQ(takeError(path), path.string() +
                               ":7: column 1 (Timecode): the timecode goes back or repeats: 10:23:11:03.368 after the "
                               "previous row's");
  std::string badTimecode = liveLink;
  badTimecode.replace(badTimecode.find("10:23:11:05.368"), 15, "10:23:11");
  path = write("timecode.csv", badTimecode);
  EXPECT_EQ(takeError(path),
            path.string() + ":7: column 1 (Timecode): expected a timecode HH:MM:SS:FF.mmm, got \"10:23:11\"");
  // A row cut short.
  path = write("short.csv", liveLink.substr(0, liveLink.rfind(',', liveLink.size() - 3)) + "\n");
  EXPECT_EQ(takeError(path), path.string() + ":46: 62 fields, but the header names 63 columns");

  const std::string openFace = fileText(takes / "openface-smile.csv");
  std::string noTime = openFace;
  noTime.replace(noTime.find("timestamp"), 9, "time");
  path = write("notime.csv", noTime);
  EXPECT_EQ(takeError(path, "openface"),
            path.string() + ":1: no column timestamp (an OpenFace FeatureExtraction CSV has timestamp, confidence, "
                            "success and AUxx_r)");
  std::string badIntensity = openFace;
  badIntensity.replace(badIntensity.find(", 0.27,"), 7, ", high,");
  path = write("intensity.csv", badIntensity);
  EXPECT_EQ(takeError(path), path.string() + ":3: column 24 (AU06_r): expected a number, got \"high\"");
  std::string backwards = openFace;
  backwards.replace(backwards.find("4, 0, 0.100"), 11, "4, 0, 0.010");
  path = write("backwards.csv", backwards);
  EXPECT_EQ(takeError(path), path.string() +
                               ":5: column 3 (timestamp): the timestamp goes back or repeats: 0.010 after the previous "
                               "row's");

  path = write("bad.tsv", "0.00\tX\n0.20\tA\n0.10\tB\n");
  EXPECT_EQ(takeError(path), path.string() + ":3: column 1 (time): 0.10 is not after the previous cue's start");
  path = write("shape.tsv", "0.00\tX\n0.20\tQ\n");
  EXPECT_EQ(takeError(path, "rhubarb-tsv"),
            path.string() + ":2: column 2 (mouth shape): expected one of A, B, C, D, E, F, G, H, X, got \"Q\"");
  path =
    write("bad.json",
          R"({"mouthCues": [{"start": 0, "end": 0.2, "value": "X"}, {"start": 0.1, "end": "0.3", "value": "A"}]})");
  EXPECT_EQ(takeError(path), path.string() + ": /mouthCues/1/end: expected a number, got \"0.3\"");
  std::string xml = fileText(takes / "rhubarb-sentence.xml");
  xml.replace(xml.find(">D<"), 3, ">Q<");
  path = write("bad.xml", xml);
  EXPECT_EQ(takeError(path), path.string() + ":10: <mouthCue>: expected one of A, B, C, D, E, F, G, H, X, got \"Q\"");
  xml = fileText(takes / "rhubarb-sentence.xml");
  xml.replace(xml.find(" end=\"0.30\""), 11, "");
  path = write("noend.xml", xml);
  EXPECT_EQ(takeError(path), path.string() + ":9: <mouthCue>: expected the attribute end=\"seconds\"");
  path = write("overlap.json",
               R"({"mouthCues": [{"start": 0, "end": 0.2, "value": "X"}, {"start": 0.1, "end": 0.3, "value": "A"}]})");
  EXPECT_EQ(takeError(path), path.string() + ": /mouthCues/1/start: starts before the previous cue ends (0.200000)");
}

TEST_F(ClipImport, AnEnormousTakeIsRefusedBeforeItIsRead)
{
  // A sparse file past the limit: no disk is used, and nothing is read.
  const fs::path path = write("huge.csv", fileText(takes / "livelink-smile.csv"));
  fs::resize_file(path, model::limits::maxTakeBytes + 1);
  const std::string error = takeError(path);
  EXPECT_EQ(error.rfind(path.string() + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("too large"), std::string::npos) << error;
}

// The largest difference between two clips' primitives at every frame of `a`, each in fractions
// of the primitive's usual range.
double largestDifference(const model::Clip& a, const model::Clip& b, const model::PrimitiveSet& primitives)
{
  const model::PrimitiveValues rest = primitives.defaults();
  double largest = 0;
  const auto frames = static_cast<int>(std::lround(a.endTime() * a.fps));
  for (int f = 0; f <= frames; ++f)
  {
    const double t = f / a.fps;
    const model::PrimitiveValues va = a.evaluate(t, primitives, rest);
    const model::PrimitiveValues vb = b.evaluate(t, primitives, rest);
    for (int p = 0; p < primitives.size(); ++p)
    {
      const double range = primitives[p].usualMax - primitives[p].usualMin;
      largest = std::max(largest, std::fabs(va[static_cast<size_t>(p)] - vb[static_cast<size_t>(p)]) / range);
    }
  }
  return largest;
}

TEST_F(ClipImport, ALiveLinkRoundTripReproducesTheCurves)
{
  model::Document doc = model::defaultDocument();
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  const model::Vocabularies layers = model::builtInVocabularies(primitives);
  const auto importClip = [&](const fs::path& path, double tolerance) {
    model::TakeToClipReport report;
    return model::takeToClip(readTake(path).take, layers, primitives, "take", {.tolerance = tolerance}, report);
  };
  const auto exported = [&](const model::Clip& clip, const std::string& extension = ".csv") {
    const fs::path out = dir_ / (clip.name + "-out" + extension);
    registry_.clipExporterFor(out).write(doc, clip, out,
                                         Options::resolve(registry_.clipExporterFor(out).options(), {}, ""));
    return out;
  };
  for (const double tolerance : {0.0, 0.005})
  {
    const model::Clip first = importClip(takes / "livelink-smile.csv", tolerance);
    const model::Clip second = importClip(exported(first), tolerance);
    EXPECT_EQ(second.fps, first.fps);
    EXPECT_EQ(second.curves.size(), first.curves.size());
    // Without key reduction the curves come back to within float text's rounding; with it, each
    // import keeps its curves within the tolerance of the frames, so the two within twice it.
    EXPECT_LT(largestDifference(first, second, primitives), tolerance == 0 ? 1e-5 : 2 * tolerance + 1e-5) << tolerance;
  }
  // A clip made in Mien (the default face's Talk: Bezier curves on the jaw and both smiles).
  const model::Clip talk = *doc.findClip("Talk");
  const model::Clip back = importClip(exported(talk), 0);
  EXPECT_LT(largestDifference(talk, back, primitives), 1e-5);
  // And as an action-unit CSV, read back by the OpenFace importer.
  const fs::path au = exported(talk, ".au.csv");
  EXPECT_EQ(registry_.clipImporterFor(au).name(), "openface");
  EXPECT_LT(largestDifference(talk, importClip(au, 0), primitives), 1e-5);
}

// Never a crash and never half a take: every mutation of every fixture is read whole (times
// increasing, every channel a value per frame) or refused with a FileFormatError.
TEST_F(ClipImport, MutatedTakesAreReadWholeOrRefused)
{
  std::mt19937 random(17);
  for (const char* fixture : {"livelink-smile.csv", "openface-smile.csv", "rhubarb-sentence.tsv",
                              "rhubarb-sentence.json", "moho-sentence.dat", "papagayo-sentence.pgo"})
  {
    const std::string original = fileText(takes / fixture);
    const std::string importer = registry_.clipImporterFor(takes / fixture).name();
    int refused = 0;
    for (int trial = 0; trial < 150; ++trial)
    {
      std::string text = original;
      const int edits = 1 + static_cast<int>(random() % 4);
      for (int e = 0; e < edits; ++e)
      {
        const size_t at = random() % text.size();
        switch (random() % 4)
        {
          case 0: text[at] = static_cast<char>(random() % 256); break;
          case 1: text.erase(at, 1 + random() % 20); break;
          case 2: {
            static constexpr char punctuation[] = ",\n\t:.-e9\"{}[]"; // what readers split on
            text.insert(at, std::string(1 + random() % 3, punctuation[random() % (sizeof(punctuation) - 1)]));
            break;
          }
          default: text.resize(at); break;
        }
        if (text.empty())
        {
          text = "x";
        }
      }
      const fs::path path = write(std::string("mutated-") + fixture, text);
      try
      {
        const model::Take take = readTakeWith(registry_.clipImporterFor(path, importer), path).take;
        for (size_t f = 1; f < take.times.size(); ++f)
        {
          ASSERT_GT(take.times[f], take.times[f - 1]) << fixture << " trial " << trial;
        }
        for (const model::TakeChannel& c : take.channels)
        {
          ASSERT_EQ(c.values.size(), take.times.size()) << fixture << " trial " << trial;
          for (const float v : c.values)
          {
            ASSERT_TRUE(std::isfinite(v)) << fixture << " trial " << trial;
          }
        }
      }
      catch (const model::FileFormatError&)
      {
        ++refused;
      }
    }
    EXPECT_GT(refused, 0) << fixture;
  }
}

} // namespace
} // namespace mien::plugin
