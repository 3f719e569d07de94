// Papagayo's (and Papagayo-NG's) own document, .pgo: a text file of lines, in this order (the
// indentation is tabs, read as blanks):
//   lipsync version 1
//   the sound file's path
//   frames per second (an integer)
//   the sound's length in frames
//   the number of voices, then each voice:
//     its name; its text (lines joined by '|'); the number of phrases, then each phrase:
//       its text; its first frame; its last frame; the number of words, then each word:
//         "text first last phonemes", then each phoneme: "frame shape"
// Frames count from 0, at the file's rate; the shapes are Preston Blair's (MBP, etc, E, AI, O, U,
// WQ, FV, L, rest), or Papagayo-NG's Rhubarb set (A-H, X). A phoneme holds until the next one in its word or the word's last frame; the
// mouth rests outside the words, as Papagayo's own Moho export reads it. One voice becomes the
// take (the first, or the one the "voice" option names); the rest are reported.

#include "clips/ClipImporters.h"
#include "clips/CsvReader.h"
#include "clips/LipSync.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/base/TextScanner.h"

#include <algorithm>
#include <optional>

namespace mien::plugin
{
namespace
{

// No count in a .pgo may exceed this (voices, phrases, words, a word's phonemes): each is a line
// or more, so a larger count is a damaged file, refused before anything is read for it.
constexpr long long maxCount = static_cast<long long>(model::limits::maxTakeFrames);
constexpr long long maxFrame = 100'000'000;

// The lines of the document one at a time, exactly (a phrase's text may be empty), each error
// naming the file and the line.
class PgoLines
{
public:
  PgoLines(std::string_view text, std::string source)
    : text_(text)
    , source_(std::move(source))
  {
    if (text_.starts_with("\xEF\xBB\xBF"))
    {
      text_.remove_prefix(3);
    }
  }

  // The next line, without its line break or the blanks around it. Fails when the file ends.
  std::string_view next(const std::string& what)
  {
    if (pos_ >= text_.size())
    {
      throw model::FileFormatError(source_ + ":" + std::to_string(line_ + 1) + ": the file ends early: expected " +
                                   what);
    }
    ++line_;
    std::size_t end = text_.find('\n', pos_);
    end = end == std::string_view::npos ? text_.size() : end;
    std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    const std::size_t begin = line.find_first_not_of(model::TextScanner::allBlanks);
    if (begin == std::string_view::npos)
    {
      return {};
    }
    line.remove_prefix(begin);
    return line.substr(0, line.find_last_not_of(model::TextScanner::allBlanks) + 1);
  }
  // The next line split into tokens.
  model::TextScanner scan(const std::string& what)
  {
    const std::string_view line = next(what);
    model::TextScanner scanner(line, source_, line_);
    if (!scanner.nextLine(false))
    {
      fail("expected " + what + ", got an empty line");
    }
    return scanner;
  }
  // The next line as one integer in [min, max].
  long long number(const std::string& what, long long min, long long max)
  {
    model::TextScanner scanner = scan(what);
    const long long value = scanner.integer(what, min, max);
    if (!scanner.atLineEnd())
    {
      scanner.fail("expected only " + what + " on the line");
    }
    return value;
  }
  [[noreturn]] void fail(const std::string& message) const
  {
    throw model::FileFormatError(source_ + ":" + std::to_string(line_) + ": " + message);
  }

private:
  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

struct Voice
{
  std::string name;
  std::vector<MouthCue> cues;  // in frames, not yet seconds
  long long lastFrame = -1;    // the last word's last frame
  bool rhubarbLetters = false; // Papagayo-NG's Rhubarb set rather than Preston Blair's
};

// One voice, its words in order: the mouth rests before, between and after them.
Voice readVoice(PgoLines& lines)
{
  Voice voice;
  voice.name = std::string(lines.next("the voice's name").substr(0, model::limits::maxNameBytes));
  lines.next("the voice's text");
  long long previous = -1; // the last phoneme's frame: none may go back before it
  const auto cue = [&](model::TextScanner& at, long long frame, const std::string& viseme) {
    if (!voice.cues.empty() && voice.cues.back().start == static_cast<double>(frame))
    {
      // A rest where a word begins gives way to the word's shape; of two phonemes on one frame
      // (Papagayo puts them there when a word has more phonemes than frames) the later shows.
      voice.cues.back().viseme = viseme;
      return;
    }
    if (!voice.cues.empty() && voice.cues.back().viseme == viseme)
    {
      return; // the same shape goes on
    }
    if (voice.cues.size() >= model::limits::maxTakeFrames)
    {
      at.fail("more than " + std::to_string(model::limits::maxTakeFrames) + " mouth shapes");
    }
    voice.cues.push_back({static_cast<double>(frame), viseme});
  };
  const long long phrases = lines.number("the number of phrases", 0, maxCount);
  for (long long p = 0; p < phrases; ++p)
  {
    lines.next("a phrase's text");
    const long long first = lines.number("the phrase's first frame", 0, maxFrame);
    const long long last = lines.number("the phrase's last frame", first, maxFrame);
    const long long words = lines.number("the number of words", 0, maxCount);
    for (long long w = 0; w < words; ++w)
    {
      model::TextScanner word = lines.scan("a word: its text, first frame, last frame and number of phonemes");
      word.token();
      const long long start = word.integer("the word's first frame (column 2)", first, last);
      const long long end = word.integer("the word's last frame (column 3)", start, last);
      const long long phonemes = word.integer("the number of phonemes (column 4)", 0, maxCount);
      if (!word.atLineEnd())
      {
        word.fail("expected four columns: the word's text, first frame, last frame and number of phonemes");
      }
      if (start <= voice.lastFrame)
      {
        word.fail("the word starts at frame " + std::to_string(start) + ", not after the previous word's last frame " +
                  std::to_string(voice.lastFrame));
      }
      cue(word, voice.lastFrame + 1, "sil");
      cue(word, start, "sil");
      for (long long i = 0; i < phonemes; ++i)
      {
        model::TextScanner phoneme = lines.scan("a phoneme: its frame and mouth shape");
        const long long frame = phoneme.integer("the phoneme's frame (column 1)", start, end);
        const std::string shape(phoneme.token());
        const std::string viseme = switchViseme(shape);
        if (viseme.empty())
        {
          phoneme.fail("column 2 (mouth shape): expected one of MBP, etc, E, AI, O, U, WQ, FV, L, rest, got \"" +
                       shape.substr(0, 40) + "\"");
        }
        if (!phoneme.atLineEnd())
        {
          phoneme.fail("expected two columns, a frame and a mouth shape");
        }
        if (frame < previous)
        {
          phoneme.fail("column 1 (frame): " + std::to_string(frame) +
                       " goes back before the previous phoneme's frame " + std::to_string(previous));
        }
        cue(phoneme, frame, viseme);
        voice.rhubarbLetters = voice.rhubarbLetters || isRhubarbLetter(shape);
        previous = frame;
      }
      voice.lastFrame = end;
    }
  }
  return voice;
}

class PapagayoImporter final : public ClipImporter
{
public:
  std::string name() const override { return "papagayo"; }
  std::vector<std::string> extensions() const override { return {".pgo"}; }
  int score(const std::filesystem::path& path) const override
  {
    return extensionScore(path, extensions()) > 0 && fileStart(path.string(), 64).find("lipsync version 1") < 4 ? 95
                                                                                                                : 0;
  }
  std::vector<OptionSpec> options() const override
  {
    std::vector<OptionSpec> specs = lipSyncOptions("0", "The clip's frame rate; 0: the file's own");
    specs.push_back(
      {"voice", "string", "",
       "The voice to read, by its name or its number from 1 (a .pgo may hold several); empty: the first"});
    return specs;
  }
  TakeResult read(const std::filesystem::path& path, const Options& options) const override
  {
    const std::string text = model::readInputFile(path, model::limits::maxTakeBytes);
    PgoLines lines(text, path.string());
    if (lines.next("the first line, lipsync version 1") != "lipsync version 1")
    {
      lines.fail("expected the first line to be \"lipsync version 1\"");
    }
    lines.next("the sound file's path");
    const long long fileFps = lines.number("the frame rate", 1, 1000);
    const long long length = lines.number("the sound's length in frames", 0, maxFrame);
    const long long count = lines.number("the number of voices", 0, maxCount);
    if (count == 0)
    {
      lines.fail("the document has no voices, so no mouth shapes");
    }
    const std::string& wanted = options.text("voice");
    std::vector<Voice> voices;
    std::optional<std::size_t> chosen;
    for (long long v = 0; v < count; ++v)
    {
      voices.push_back(readVoice(lines));
      if (!chosen && (wanted.empty() || wanted == voices.back().name || wanted == std::to_string(v + 1)))
      {
        chosen = voices.size() - 1;
      }
      else
      {
        voices.back().cues.clear(); // read to check it, not kept
      }
    }
    const std::string source = path.string();
    if (!chosen)
    {
      std::string names;
      for (const Voice& voice : voices)
      {
        names += (names.empty() ? "\"" : ", \"") + voice.name + "\"";
      }
      throw model::FileFormatError(source + ": no voice \"" + wanted + "\" (the voices: " + names + ")");
    }
    Voice& voice = voices[*chosen];
    if (voice.cues.empty())
    {
      throw model::FileFormatError(source + ": the voice \"" + voice.name + "\" has no words");
    }
    resolveSwitchShapes(voice.cues, voice.rhubarbLetters);
    // The mouth rests after the last word, as long as the sound lasts.
    voice.cues.push_back({static_cast<double>(voice.lastFrame + 1), "sil"});
    const double frameFps = static_cast<double>(fileFps);
    for (MouthCue& cue : voice.cues)
    {
      cue.start /= frameFps;
    }
    const double fps = options.number("fps") == 0 ? frameFps : options.number("fps");
    const double end = std::max(heldEnd(voice.cues, fps, options), static_cast<double>(length - 1) / frameFps);
    TakeResult result = lipSync(voice.cues, end, fps, options, source);
    if (voices.size() > 1)
    {
      result.warnings.push_back(source + ": " + std::to_string(voices.size()) + " voices; read \"" + voice.name +
                                "\" (the option voice=NAME picks another)");
    }
    return result;
  }
};

} // namespace

std::unique_ptr<ClipImporter> makePapagayoImporter()
{
  return std::make_unique<PapagayoImporter>();
}

} // namespace mien::plugin
