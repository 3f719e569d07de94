#pragma once
// Lip-sync tracks (a mouth shape per stretch of time) as takes in the viseme layer, with
// co-articulation: a shape eases in as the one before eases out, so the mouth moves through its
// shapes instead of jumping between them.

#include "model/vocabulary/Take.h"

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

} // namespace mien::plugin
