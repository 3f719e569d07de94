#pragma once
// What a reader accepts. Beyond these a file is refused with a clear error rather than
// allocating without bound; each is far above any real face rig.

#include <cstddef>
#include <cstdint>

namespace mien::model::limits
{
inline constexpr std::size_t maxVertices = 10'000'000;
inline constexpr std::size_t maxTriangles = 20'000'000;
inline constexpr std::size_t maxMuscles = 4096;
inline constexpr std::size_t maxTags = 256;
inline constexpr std::size_t maxWrinkles = 4096;
inline constexpr std::size_t maxExpressions = 100'000;
inline constexpr std::size_t maxClips = 10'000;
inline constexpr std::size_t maxMorphTargets = 4096;
inline constexpr std::size_t maxMeshParts = 4096;
inline constexpr std::size_t maxStringBytes = 4096;
inline constexpr std::size_t maxNameBytes = 256; // muscle, tag, expression and clip names
inline constexpr std::size_t maxJsonDepth = 64;  // nesting of JSON arrays and objects
inline constexpr std::uintmax_t maxFileBytes = 2'000'000'000;
inline constexpr std::size_t maxVocabularyUnits = 4096; // units of one vocabulary layer
inline constexpr std::uintmax_t maxVocabularyBytes = 16'000'000;
// Takes (capture and lip-sync files): a 60 fps take of 4.6 hours is a million frames, the most a
// curve keeps (Curve::maxKeys); a Live Link Face CSV of that length is about 400 MB.
inline constexpr std::uintmax_t maxTakeBytes = 512'000'000;
inline constexpr std::size_t maxTakeFrames = 1'000'000;
} // namespace mien::model::limits
