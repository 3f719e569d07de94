#pragma once
// Pose evaluation: primitives -> muscles in order -> wrinkles -> jaw -> eyelids -> eyes -> head -> normals,
// always from the rest positions (so reset is free and the result is deterministic).
//
// Waters' muscles act in sequence, each on the positions the previous one left, but every step
// reads and writes one vertex only. So the fast path runs all muscles over one block of nearby
// vertices before the next block (blocks in parallel, in a few runs a thread cut by the last
// evaluation's costs: CostSplit.h), and skips a muscle for a block whose
// bounding box lies beyond the muscle's reach. Blocks are runs of 256 vertices in Morton
// (Z-curve) order of the rest shape, so they are compact whatever order the file's vertices
// come in; the vertex order itself is never changed. Normals are recomputed only in
// 64-vertex patches near a moved vertex; elsewhere the rest normals are exact. Lanes are four wide
// (SSE) or eight (AVX2), chosen at run time (Simd.h). The result is bit-for-bit the one of the
// plain loop in evaluateReference(), whichever width runs, which tests check.

#include "model/rig/Face.h"
#include "model/rig/MuscleKernels.h"
#include "model/rig/Primitive.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace mien::model
{

namespace detail
{
struct HingeTurn;        // HingeTurn.h
struct BlockCoordinates; // MuscleLanes.h
} // namespace detail

class PoseEvaluator
{
public:
  static constexpr int blockSize = 256; // vertices a muscle is culled against together
  static constexpr int patchSize = 64;  // vertices whose normals are refreshed together

  // Precomputes the blocks of `face.mesh` and which of its vertices the muscles leave alone (the
  // parts whose `muscles` is false); `face` must outlive the evaluator and its mesh and parts must
  // not change (build a new evaluator for a new mesh). Rig, tags and eyes are read afresh on
  // every evaluation, so they may be edited between poses (the muscle-hold tag's shares are
  // worked out again when it has changed).
  explicit PoseEvaluator(const Face& face);

  // `values` are indexed as PrimitiveSet(face.rig): muscles first, then the fixed primitives.
  // Throws std::invalid_argument when the count does not match.
  void evaluate(const PrimitiveValues& values, PosedFace& out);

  // The plain loop over every vertex and muscle, single-threaded: the definition of the result.
  static void evaluateReference(const Face& face, const PrimitiveValues& values, PosedFace& out);

private:
  int blockBegin(int b) const { return b * blockSize; }
  int blockEnd(int b) const;
  int patchBegin(int p) const { return p * patchSize; }
  int patchEnd(int p) const;
  // Construction's steps: which patches a patch's normals depend on, and the triangles it owns.
  void buildNormalDependencies();
  void buildPatchTriangles();
  // evaluate()'s steps (PoseEvaluator.cpp, PoseBlocks.cpp). The jaw's and lids' turns (none
  // where a hinge turns nothing), and a tag's entries of one block.
  using HingeTurns = std::array<const detail::HingeTurn*, 3>;
  struct TagEntries
  {
    size_t begin = 0, end = 0;
  };
  // The blocks are runs of the arrays and `vertices` is strictly increasing, within the mesh.
  bool inBlockOrder(const std::vector<int>& vertices) const;
  // Steps 1 and 2 in one pass, where inBlockOrder holds for every tag that turns.
  void evaluateBlocks(const std::vector<AnyMuscleKernel>& kernels, const HingeTurns& turns);
  void evaluateBlock(int b, const std::vector<AnyMuscleKernel>& kernels, const HingeTurns& turns,
                     const std::array<TagEntries, 3>& entries);
  // Otherwise, step 1 block by block (its patches put back to rest, then the muscles) before the tags.
  void restoreBlock(int b);
  void displaceBlock(int b, const std::vector<AnyMuscleKernel>& kernels);
  bool nearMoved(int b) const;
  // The muscle shares (muscleShares) by block, again where the muscle-hold tag is not the one seen.
  void updateMuscleShares();
  // Where a vertex that keeps `share` of the muscles' displacement goes: the one formula of the
  // fast path and the plain loop, so that their bits agree.
  static float heldBack(float rest, float moved, float share) { return rest + share * (moved - rest); }
  // A vertex of share > 0 drawn back towards rest, where the muscles moved it (x, y, z unchanged
  // where they did not: heldBack of an unmoved coordinate could turn a -0 into a 0).
  static void drawBack(const float* rest, float share, float& x, float& y, float& z)
  {
    if (x != rest[0] || y != rest[1] || z != rest[2])
    {
      x = heldBack(rest[0], x, share);
      y = heldBack(rest[1], y, share);
      z = heldBack(rest[2], z, share);
    }
  }
  void writeOutput(const std::optional<Eigen::Matrix3f>& head, PosedFace& out);
  // The wrinkles' contractions in this pose, and their entries by block again where the rig's
  // wrinkles are not the ones seen.
  void updateWrinkles(const PrimitiveValues& values);
  void placeWrinkles(); // wrinklesSeen_ by block
  // Whether a wrinkle of block b is driven in this pose; then block b's driven wrinkles on its
  // (loaded) coordinates, after its muscles, their vertices flagged as moved.
  bool wrinkled(int b) const;
  void wrinkleBlock(int b, int first, detail::BlockCoordinates& c, unsigned char* moved) const;

  const Face& face_;
  int blockCount_ = 0;
  std::vector<int> order_;     // vertex indices in Morton order; block b is a run of it
  bool identityOrder_ = false; // order_ is 0, 1, 2, ...: blocks are runs of the arrays
  int patchCount_ = 0;
  std::vector<int> patchOf_; // per vertex, its patch
  std::vector<Eigen::AlignedBox3f> restBoxes_;
  // The vertices of block b that keep less than all of the muscles' displacement, by their place in
  // it, and their shares: heldInBlock_[heldOffsets_[b]..[b+1]). The muscles' lanes run over them
  // with the rest (a vertex's result depends on it alone); then those of share 0 are put back
  // where the muscles found them and the others drawn back towards it (heldBack).
  std::vector<int> heldOffsets_;
  std::vector<std::uint16_t> heldInBlock_;
  std::vector<float> heldShare_;
  std::optional<Tag> holdSeen_; // the muscle-hold tag the shares were worked from (none: no tag)
  // The rig's wrinkles by block: wrinkleEntries_[wrinkleOffsets_[b]..[b+1]) are block b's, in the
  // rig's order of wrinkles and each wrinkle's own order within it, so that a vertex's offsets add
  // up as in the plain loop; worked out again when the rig's wrinkles are not those seen.
  struct WrinkleEntry
  {
    std::uint16_t inBlock; // the vertex's place in its block
    int wrinkle;
    float depth;
  };
  std::vector<int> wrinkleOffsets_;
  std::vector<WrinkleEntry> wrinkleEntries_;
  std::vector<Wrinkle> wrinklesSeen_;
  std::vector<float> wrinkleContraction_; // per wrinkle, in this pose
  // Patches whose vertices share a triangle with patch p: normalDeps_[depOffsets_[p]..[p+1]).
  // If none of them moved, patch p keeps its rest normals.
  std::vector<int> depOffsets_;
  std::vector<int> normalDeps_;
  // The skin's positions before the head turns them (muscles and tags act on them; the normals
  // are worked from them), and one column of padding. Between evaluations they keep the last pose: each block puts back to
  // rest the patches the last evaluation moved before its muscles act.
  Eigen::Matrix3Xf posed_;
  // What moved in this evaluation, per patch: to skip whole patches, and to know what to put
  // back next time.
  std::vector<unsigned char> patchMoved_;
  // What each block and patch cost in the last evaluation (in vertices through a step), and the
  // runs the threads took by them (CostSplit.h): each thread keeps to one part of the mesh.
  std::vector<float> blockCost_;
  std::vector<float> patchCost_;
  std::vector<int> blockBounds_;
  std::vector<int> patchBounds_;
  // The triangles round each patch's vertices: patch p's are the slots
  // [patchTriangleOffsets_[p], patchTriangleOffsets_[p + 1]), their corners patchCorners_[3 slot ..].
  // vertexSlots_ holds, for the vertices in block order, the slots of their triangles (the mesh's
  // vertexTriangles() order, counted from their patch's first slot), vertex after vertex; patch p's
  // begin at vertexSlotOffsets_[p], and slotCounts_[i] are the i-th vertex's in block order.
  std::vector<int> patchTriangleOffsets_;
  std::vector<int> patchCorners_;
  int maxPatchTriangles_ = 0;
  std::vector<std::uint16_t> vertexSlots_;
  std::vector<int> vertexSlotOffsets_;
  std::vector<std::uint16_t> slotCounts_;
};

} // namespace mien::model
