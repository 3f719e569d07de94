#pragma once
// Undo merge ids: edits with the same nonzero id (one slider sweep, one handle or key drag) merge
// into one undo step. One generator for the whole program, so that gestures from different docks
// (the composer's sliders, the curve editor, the viewport) never share an id. Header-only and
// free of dependencies, so that the curve editor's library (below the workstation) uses it too.

#include <atomic>

namespace mien::gui
{

// A new nonzero id for one gesture; never reused in a process.
inline int newMergeId()
{
  static std::atomic<int> next{1};
  return next++;
}

} // namespace mien::gui
