#pragma once
// Lip-sync tracks (a mouth shape per stretch of time) as takes in the viseme layer, with
// co-articulation: a shape eases in as the one before eases out, so the mouth moves through its
// shapes instead of jumping between them.

#include "model/vocabulary/Take.h"
#include "plugin/Plugin.h"

#include <string>
#include <vector>

namespace mien::plugin
{

struct MouthCue
{
  double start = 0;   // seconds; a cue lasts until the next one starts
  std::string viseme; // a unit of the viseme layer ("PP", "aa", "sil")
};

// Rhubarb Lip Sync's mouth shapes as visemes: A closed (P, B, M) -> PP, B clenched (K, S, T, EE)
// -> kk, C open (EH, AE) -> E, D wide (AA) -> aa, E rounded (AO, ER) -> oh, F puckered (UW, OW, W)
// -> ou, G (F, V) -> FF, H (L) -> nn, X rest -> sil. Empty for anything else.
std::string rhubarbViseme(std::string_view shape);

// Frames at `fps` from the first cue's start to `end`. Each boundary between two cues is eased
// over `ease` seconds either side, less where a cue is shorter (at most half of each neighbour),
// so every cue still reaches its full shape: the weight of cue i is S((t - start_i) / h_i) -
// S((t - start_i+1) / h_i+1), with S the raised-cosine step (0 before -1, 1 after 1, smooth
// between). The weights of all cues sum to 1 at every instant.
model::Take lipSyncTake(const std::vector<MouthCue>& cues, double end, double fps, double ease);

// Preston Blair's mouth shapes (Papagayo's, and Rhubarb's with --datUsePrestonBlair) as visemes:
// MBP -> PP, etc -> kk, E -> E, AI -> aa, O -> oh, U and WQ -> ou, FV -> FF, L -> nn, rest -> sil,
// case-insensitively; Rhubarb's letters as rhubarbViseme. Empty for anything else. "E" is both
// Rhubarb's E (rounded: oh) and Preston Blair's (open and spread: E): it gives ambiguousE, which
// resolveSwitchShapes settles for the whole track once it is read.
std::string switchViseme(std::string_view shape);
inline constexpr std::string_view ambiguousE = "E?";
// Whether `shape` is one of Rhubarb's letters other than E (A-D, F-H, X).
bool isRhubarbLetter(std::string_view shape);
// Each ambiguousE as Rhubarb's E when the track has other Rhubarb letters, else as Preston Blair's.
void resolveSwitchShapes(std::vector<MouthCue>& cues, bool rhubarbLetters);

// The options every lip-sync importer has: "fps" (the clip's frame rate, `fps` by default) and
// "ease" (lipSyncTake's, in seconds).
std::vector<OptionSpec> lipSyncOptions(const char* fps = "30",
                                       const char* fpsHelp = "The clip's frame rate (a lip-sync track is in seconds)");

// Where a track whose last cue is held ends: a frame after it, or as long as its easing needs.
double heldEnd(const std::vector<MouthCue>& cues, double fps, const Options& options);

// The cues as a take sampled at `fps` (checked: in (0, 1000]) and eased by the "ease" option.
// Throws FileFormatError naming `source` when there are no cues or the take would be longer than
// limits::maxTakeFrames.
TakeResult lipSync(const std::vector<MouthCue>& cues, double end, double fps, const Options& options,
                   const std::string& source);

} // namespace mien::plugin
