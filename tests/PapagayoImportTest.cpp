// The Papagayo document importer (plugins/clips/PapagayoImporter.cpp) on our own fixture of
// "Bob, make my map." (tests/data/takes/make-fixtures.py): Preston Blair's shapes at the file's
// frames and rate, the mouth at rest between words, one voice of several chosen, and damaged
// documents refused naming the file and line, with nothing read.

#include "ClipImportFixture.h"
#include "model/generator/DefaultFace.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <gtest/gtest.h>

namespace mien::plugin
{
namespace
{

namespace fs = std::filesystem;

const fs::path sentence = takes / "papagayo-sentence.pgo";

// A document of `voices` (each already written as its lines) after the usual header.
std::string document(const std::string& voices, int count, const std::string& fps = "24")
{
  return "lipsync version 1\nsentence.wav\n" + fps + "\n44\n" + std::to_string(count) + "\n" + voices;
}

// A voice of one phrase of one word with the given phoneme lines.
std::string voice(const std::string& name, const std::string& word, const std::string& phonemes)
{
  return "\t" + name + "\n\thello\n\t1\n\t\thello\n\t\t0\n\t\t40\n\t\t1\n\t\t\t" + word + "\n" + phonemes;
}

TEST_F(ClipImport, PapagayoDocumentsKeepTheirFramesAndRate)
{
  const TakeResult result = readTake(sentence);
  const model::Take& take = result.take;
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_EQ(take.fps, 24);
  ASSERT_EQ(take.times.size(), 44u); // frames 0 to 43: the sound's 44 frames
  EXPECT_DOUBLE_EQ(take.times.front(), 0.0);
  // Frame f of the take is the document's frame f: MBP 5-6, O 7-10, rest 13-15, AI 26-29, MBP 38-40.
  EXPECT_NEAR(weightsAt(take, 2)["sil"], 1.0f, 1e-5f);
  EXPECT_NEAR(weightsAt(take, 6)["PP"], 1.0f, 1e-5f);
  EXPECT_NEAR(weightsAt(take, 9)["oh"], 1.0f, 1e-5f);
  EXPECT_NEAR(weightsAt(take, 14)["sil"], 1.0f, 1e-5f);
  EXPECT_NEAR(weightsAt(take, 20)["E"], 1.0f, 1e-5f);
  EXPECT_NEAR(weightsAt(take, 28)["aa"], 1.0f, 1e-5f);
  EXPECT_NEAR(weightsAt(take, 39)["PP"], 1.0f, 0.05f); // full at 39.5, between two frames
  EXPECT_NEAR(weightsAt(take, 43)["sil"], 1.0f, 1e-5f);
  EXPECT_GT(weightsAt(take, 7)["PP"], 0.05f); // eased: O comes in as MBP goes out
  EXPECT_GT(weightsAt(take, 7)["oh"], 0.05f);
  // Sampled at another rate, the same times.
  const model::Take at30 = readTake(sentence, {{"fps", "30"}}).take;
  EXPECT_EQ(at30.fps, 30);
  EXPECT_NEAR(weightsAt(at30, 11)["oh"], 1.0f, 1e-5f); // 0.367 s: the document's frame 8.8

  // Windows line ends and a byte order mark read the same.
  std::string crlf = "\xEF\xBB\xBF";
  for (const char c : fileText(sentence))
  {
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  }
  const model::Take windows = readTake(write("windows.pgo", crlf)).take;
  ASSERT_EQ(windows.times.size(), take.times.size());
  for (std::size_t f = 0; f < take.times.size(); ++f)
  {
    EXPECT_EQ(weightsAt(windows, f), weightsAt(take, f)) << f;
  }
}

TEST_F(ClipImport, PapagayoClosesTheMouthOnBilabialsAndOpensItOnVowels)
{
  const model::Document doc = model::defaultDocument();
  const model::PrimitiveSet primitives = doc.buildPrimitives();
  const model::Vocabularies layers = model::builtInVocabularies(primitives);
  model::TakeToClipReport report;
  const model::Clip clip = model::takeToClip(readTake(sentence).take, layers, primitives, "sentence", {}, report);
  EXPECT_TRUE(report.warnings.empty());
  const model::Curve& jaw = clip.curves.at("jaw");
  const model::Curve& lips = clip.curves.at("Orbicularis_Oris_Marginalis");
  for (const double frame : {6.0, 12.0, 17.0, 25.0, 33.5, 39.0}) // the middles of the MBPs
  {
    EXPECT_LT(jaw.evaluate(frame / 24), 0.5) << frame;
    EXPECT_GT(lips.evaluate(frame / 24), 0.4) << frame;
  }
  for (const double frame : {27.5, 36.0}) // AI
  {
    EXPECT_GT(jaw.evaluate(frame / 24), 15) << frame;
  }
  for (const double frame : {8.5, 20.0}) // O, E
  {
    EXPECT_GT(jaw.evaluate(frame / 24), 7) << frame;
  }
}

TEST_F(ClipImport, PapagayoReadsOneVoiceOfSeveral)
{
  const std::string lead = voice("Lead", "hi 0 20 2", "\t\t\t\t0 MBP\n\t\t\t\t10 AI\n");
  const std::string backing = voice("Backing", "oh 2 20 1", "\t\t\t\t2 O\n");
  const fs::path two = write("two.pgo", document(lead + backing, 2));
  const TakeResult first = readTake(two);
  ASSERT_EQ(first.warnings.size(), 1u);
  EXPECT_EQ(first.warnings[0], two.string() + ": 2 voices; read \"Lead\" (the option voice=NAME picks another)");
  EXPECT_NEAR(weightsAt(first.take, 15)["aa"], 1.0f, 1e-5f);
  for (const char* pick : {"Backing", "2"})
  {
    const model::Take second = readTake(two, {{"voice", pick}}).take;
    EXPECT_NEAR(weightsAt(second, 0)["sil"], 1.0f, 1e-5f) << pick;
    EXPECT_NEAR(weightsAt(second, 15)["oh"], 1.0f, 1e-5f) << pick;
  }
  try
  {
    readTake(two, {{"voice", "Alto"}});
    ADD_FAILURE() << "no error";
  }
  catch (const model::FileFormatError& e)
  {
    EXPECT_EQ(std::string(e.what()), two.string() + ": no voice \"Alto\" (the voices: \"Lead\", \"Backing\")");
  }
  // A voice that is not read is still checked: a damaged one refuses the file.
  const fs::path bad = write("bad-second.pgo", document(lead + voice("B", "oh 2 20 1", "\t\t\t\t2 OO\n"), 2));
  EXPECT_EQ(takeError(bad), bad.string() +
                              ":24: column 2 (mouth shape): expected one of MBP, etc, E, AI, O, U, WQ, FV, "
                              "L, rest, got \"OO\"");
  fs::path none = write("none.pgo", document("", 0));
  EXPECT_EQ(takeError(none), none.string() + ":5: the document has no voices, so no mouth shapes");
  none = write("silent.pgo", document("\tQuiet\n\t\n\t0\n", 1));
  EXPECT_EQ(takeError(none), none.string() + ": the voice \"Quiet\" has no words");
}

TEST_F(ClipImport, DamagedPapagayoDocumentsAreRefusedNamingTheLine)
{
  const std::string good = fileText(sentence);
  const auto error = [&](const std::string& name, const std::string& text) {
    return takeError(write(name, text), "papagayo").substr((dir_ / name).string().size());
  };
  // The fixture with the first `from` made `to`.
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    return text.replace(text.find(from), from.size(), to);
  };
  EXPECT_EQ(error("head.pgo", "lipsync version 2\n" + good.substr(good.find('\n') + 1)),
            ":1: expected the first line to be \"lipsync version 1\"");
  EXPECT_EQ(error("truncated.pgo", good.substr(0, good.find("\t\t\t\t18 E"))),
            ":19: the file ends early: expected a phoneme: its frame and mouth shape");
  EXPECT_EQ(error("empty.pgo", ""), ":1: the file ends early: expected the first line, lipsync version 1");
  EXPECT_EQ(error("back.pgo", edited("7 O", "12 O")),
            ":16: column 1 (frame): 11 goes back before the previous phoneme's frame 12");
  EXPECT_EQ(error("fps.pgo", edited("\n24\n", "\ntwenty-four\n")),
            ":3: expected an integer for the frame rate, got \"twenty-four\"");
  EXPECT_EQ(error("phrases.pgo", edited("\t1\n", "\t99999999999\n")),
            ":8: the number of phrases 99999999999 out of range (0..1000000)");
  EXPECT_EQ(error("phonemes.pgo", edited("make 16 23 3", "make 16 23 900000")),
            ":21: expected an integer for the phoneme's frame (column 1), got \"my\"");
  EXPECT_EQ(error("last.pgo", good.substr(0, good.rfind("\t\t\t\t38 MBP"))),
            ":28: the file ends early: expected a phoneme: its frame and mouth shape");
  EXPECT_EQ(error("overlap.pgo", edited("make 16 23 3", "make 10 23 3")),
            ":17: the word starts at frame 10, not after the previous word's last frame 12");
  EXPECT_EQ(error("outside.pgo", edited("map. 32 40 3", "map. 32 41 3")),
            ":25: the word's last frame (column 3) 41 out of range (32..40)");
  EXPECT_EQ(error("columns.pgo", edited("22 etc", "22 etc x")), ":20: expected two columns, a frame and a mouth shape");
  EXPECT_EQ(error("blank.pgo", edited("\t\t5\n", "\t\t\n")),
            ":10: expected the phrase's first frame, got an empty line");
  EXPECT_EQ(error("frames.pgo", document("", 1, "0")), ":3: the frame rate 0 out of range (1..1000)");
}

} // namespace
} // namespace mien::plugin
