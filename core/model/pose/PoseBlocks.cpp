// The pose evaluator's first steps, block by block: the muscles and, in one pass with them, the
// jaw and lids where the blocks are runs of the arrays and the tags list their vertices in order;
// or else the muscles alone, the tags following in passes of their own (RigidTransforms.cpp).
#include "model/pose/BlockPass.h"
#include "model/pose/CostSplit.h"
#include "model/pose/MuscleLanes.h"
#include "model/pose/PoseEvaluator.h"
#include "model/pose/Wrinkles.h"

#include <tbb/blocked_range.h>

#include <algorithm>
#include <array>
#include <variant>

namespace mien::model
{

using detail::HingeTurn;

bool PoseEvaluator::inBlockOrder(const std::vector<int>& vertices) const
{
  if (!identityOrder_)
  {
    return false;
  }
  if (vertices.empty())
  {
    return true;
  }
  int unordered = 0; // no early exit: the loop vectorises
  for (size_t i = 1; i < vertices.size(); ++i)
  {
    unordered |= vertices[i - 1] >= vertices[i] ? 1 : 0;
  }
  return unordered == 0 && vertices.front() >= 0 && vertices.back() < static_cast<int>(order_.size());
}

void PoseEvaluator::evaluateBlocks(const std::vector<AnyMuscleKernel>& kernels, const HingeTurns& turns)
{
  detail::forEachRunByCost(blockCost_, blockBounds_, [&](const tbb::blocked_range<int>& range) {
    // Each tag's entries of block b: from where the previous block's ended (the first block of
    // the range searches for it) to the first vertex past the block (at most a block further).
    std::array<TagEntries, 3> entries{};
    for (size_t t = 0; t < turns.size(); ++t)
    {
      if (turns[t] != nullptr)
      {
        const std::vector<int>& v = turns[t]->tag->vertices;
        entries[t].end =
          static_cast<size_t>(std::lower_bound(v.begin(), v.end(), blockBegin(range.begin())) - v.begin());
      }
    }
    for (int b = range.begin(); b != range.end(); ++b)
    {
      for (size_t t = 0; t < turns.size(); ++t)
      {
        if (turns[t] != nullptr)
        {
          const std::vector<int>& v = turns[t]->tag->vertices;
          const auto from = v.begin() + static_cast<std::ptrdiff_t>(entries[t].end);
          const auto to = v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size(), entries[t].end + blockSize));
          entries[t].begin = entries[t].end;
          entries[t].end = static_cast<size_t>(std::lower_bound(from, to, blockEnd(b)) - v.begin());
        }
      }
      evaluateBlock(b, kernels, turns, entries);
    }
  });
}

// Block b in one pass: when a muscle may reach it or a tag lists its vertices, its rest positions
// into lanes, every muscle that may reach it (its box growing by what they move, so later muscles
// test against where the vertices are now), the muscle-free vertices put back, the tags' entries
// of the block; then the whole block into posed_ where anything moved in it now or in the previous
// evaluation (elsewhere posed_ holds the rest positions), and its patches' flags.
void PoseEvaluator::evaluateBlock(int b, const std::vector<AnyMuscleKernel>& kernels, const HingeTurns& turns,
                                  const std::array<TagEntries, 3>& entries)
{
  static_assert(detail::BlockCoordinates::capacity == blockSize);
  const int first = blockBegin(b);
  const int count = blockEnd(b) - first;
  const Eigen::Matrix3Xf& rest = face_.mesh.restPositions();
  detail::BlockCoordinates c;
  bool loaded = false;
  const auto load = [&] {
    if (!loaded)
    {
      detail::loadBlock(rest.col(first).data(), count, c);
      loaded = true;
    }
  };
  std::array<unsigned char, blockSize> moved{};
  Eigen::AlignedBox3f box = restBoxes_[static_cast<size_t>(b)];
  bool musclesMoved = false;
  float cost = 1.0f; // in vertices through a step: what the run split weighs next time (CostSplit.h)
  for (const AnyMuscleKernel& anyKernel : kernels)
  {
    std::visit(
      [&](const auto& kernel) {
        if (kernel.mayReach(box))
        {
          load();
          cost += static_cast<float>(2 * count); // a muscle's lanes: about twice a plain pass
          musclesMoved |= detail::displaceLanes(kernel, c, count, moved.data(), box);
        }
      },
      anyKernel);
  }
  if (musclesMoved) // the lanes ran over the held vertices too
  {
    for (int h = heldOffsets_[static_cast<size_t>(b)]; h < heldOffsets_[static_cast<size_t>(b) + 1]; ++h)
    {
      const int i = heldInBlock_[static_cast<size_t>(h)];
      const float share = heldShare_[static_cast<size_t>(h)];
      const float* r = rest.col(first + i).data();
      if (share == 0.0f)
      {
        moved[static_cast<size_t>(i)] = 0;
        c.x[i] = r[0];
        c.y[i] = r[1];
        c.z[i] = r[2];
      }
      else
      {
        drawBack(r, share, c.x[i], c.y[i], c.z[i]);
      }
    }
  }
  if (wrinkled(b))
  {
    load();
    cost += static_cast<float>(wrinkleOffsets_[static_cast<size_t>(b) + 1] - wrinkleOffsets_[static_cast<size_t>(b)]);
    wrinkleBlock(b, first, c, moved.data());
  }
  for (size_t t = 0; t < turns.size(); ++t)
  {
    if (turns[t] != nullptr && entries[t].begin != entries[t].end)
    {
      load();
      cost += static_cast<float>(entries[t].end - entries[t].begin);
      detail::turnBlockEntries(*turns[t], entries[t].begin, entries[t].end, first, c, moved.data());
    }
  }
  bool anyMoved = false;
  bool movedBefore = false;
  for (int p = first / patchSize; p * patchSize < blockEnd(b); ++p)
  {
    const auto from = moved.begin() + (patchBegin(p) - first);
    const auto to = moved.begin() + (patchEnd(p) - first);
    const bool now = loaded && std::any_of(from, to, [](unsigned char m) { return m != 0; });
    movedBefore |= patchMoved_[static_cast<size_t>(p)] != 0;
    patchMoved_[static_cast<size_t>(p)] = now ? 1 : 0;
    anyMoved |= now;
  }
  if (anyMoved || movedBefore)
  {
    cost += static_cast<float>(loaded ? 2 * count : count); // loaded and stored, or copied
    if (loaded)                                             // c holds the rest positions where nothing moved
    {
      detail::storeBlock(c, count, posed_.col(first).data());
    }
    else
    {
      posed_.middleCols(first, count) = rest.middleCols(first, count);
    }
  }
  blockCost_[static_cast<size_t>(b)] = cost;
}

bool PoseEvaluator::wrinkled(int b) const
{
  for (int e = wrinkleOffsets_[static_cast<size_t>(b)]; e < wrinkleOffsets_[static_cast<size_t>(b) + 1]; ++e)
  {
    if (wrinkleContraction_[static_cast<size_t>(wrinkleEntries_[static_cast<size_t>(e)].wrinkle)] != 0.0f)
    {
      return true;
    }
  }
  return false;
}

void PoseEvaluator::wrinkleBlock(int b, int first, detail::BlockCoordinates& c, unsigned char* moved) const
{
  const Eigen::Matrix3Xf& normals = face_.mesh.restNormals();
  for (int e = wrinkleOffsets_[static_cast<size_t>(b)]; e < wrinkleOffsets_[static_cast<size_t>(b) + 1]; ++e)
  {
    const WrinkleEntry& entry = wrinkleEntries_[static_cast<size_t>(e)];
    const float contraction = wrinkleContraction_[static_cast<size_t>(entry.wrinkle)];
    if (contraction != 0.0f)
    {
      const int i = entry.inBlock;
      const int v = identityOrder_ ? first + i : order_[static_cast<size_t>(first + i)];
      detail::wrinkleVertex(contraction, entry.depth, normals.col(v).data(), c.x[i], c.y[i], c.z[i]);
      moved[i] = 1;
    }
  }
}

// Puts the vertices that the previous evaluation moved in block b's patches back to rest.
void PoseEvaluator::restoreBlock(int b)
{
  const TriangleMesh& mesh = face_.mesh;
  for (int p = blockBegin(b) / patchSize; p * patchSize < blockEnd(b); ++p)
  {
    if (!patchMoved_[static_cast<size_t>(p)])
    {
      continue;
    }
    patchMoved_[static_cast<size_t>(p)] = 0;
    if (identityOrder_)
    {
      const int first = patchBegin(p);
      const int count = patchEnd(p) - first;
      posed_.middleCols(first, count) = mesh.restPositions().middleCols(first, count);
      continue;
    }
    for (const int* v = order_.data() + patchBegin(p); v != order_.data() + patchEnd(p); ++v)
    {
      posed_.col(*v) = mesh.restPositions().col(*v);
    }
  }
}

// Step 1 for block b: every muscle that may reach it, in order, on the block's coordinates
// (copied out of posed_ when the first muscle reaches it, and the moved vertices copied back);
// then its patches' moved flags. Linear muscles go four or eight vertices at a time, the other
// kinds vertex by vertex through the same kernel. The block's box grows by each moved vertex's
// new position, so later muscles test against where the vertices are now.
void PoseEvaluator::displaceBlock(int b, const std::vector<AnyMuscleKernel>& kernels)
{
  static_assert(detail::BlockCoordinates::capacity == blockSize);
  const int first = blockBegin(b);
  const int count = blockEnd(b) - first;
  const int* vertices = order_.data() + first;
  Eigen::AlignedBox3f box = restBoxes_[static_cast<size_t>(b)];
  detail::BlockCoordinates c;
  std::array<unsigned char, blockSize> moved{};
  bool loaded = false;
  bool blockMoved = false;
  float* positions = posed_.data();
  const auto load = [&] {
    if (!loaded)
    {
      for (int i = 0; i < count; ++i)
      {
        const float* p = positions + 3 * static_cast<size_t>(identityOrder_ ? first + i : vertices[i]);
        c.x[i] = p[0];
        c.y[i] = p[1];
        c.z[i] = p[2];
      }
      loaded = true;
    }
  };
  for (const AnyMuscleKernel& anyKernel : kernels)
  {
    blockMoved |= std::visit(
      [&](const auto& kernel) {
        if (!kernel.mayReach(box))
        {
          return false;
        }
        load();
        return detail::displaceLanes(kernel, c, count, moved.data(), box);
      },
      anyKernel);
  }
  const bool wrinkles = wrinkled(b);
  if (!blockMoved && !wrinkles)
  {
    return;
  }
  const Eigen::Matrix3Xf& rest = face_.mesh.restPositions();
  for (int h = heldOffsets_[static_cast<size_t>(b)]; blockMoved && h < heldOffsets_[static_cast<size_t>(b) + 1]; ++h)
  {
    const int i = heldInBlock_[static_cast<size_t>(h)];
    const float share = heldShare_[static_cast<size_t>(h)];
    const float* r = rest.col(identityOrder_ ? first + i : vertices[i]).data();
    if (share == 0.0f)
    {
      moved[static_cast<size_t>(i)] = 0; // posed_ keeps its rest position, where a wrinkle of it adds on
      c.x[i] = r[0];
      c.y[i] = r[1];
      c.z[i] = r[2];
    }
    else
    {
      drawBack(r, share, c.x[i], c.y[i], c.z[i]);
    }
  }
  if (wrinkles)
  {
    load();
    wrinkleBlock(b, first, c, moved.data());
  }
  for (int i = 0; i < count; ++i)
  {
    if (moved[static_cast<size_t>(i)] != 0)
    {
      const int v = identityOrder_ ? first + i : vertices[i];
      float* p = positions + 3 * static_cast<size_t>(v);
      p[0] = c.x[i];
      p[1] = c.y[i];
      p[2] = c.z[i];
    }
  }
  for (int p = first / patchSize; p * patchSize < blockEnd(b); ++p)
  {
    const auto from = moved.begin() + (patchBegin(p) - first);
    const auto to = moved.begin() + (patchEnd(p) - first);
    patchMoved_[static_cast<size_t>(p)] = std::any_of(from, to, [](unsigned char m) { return m != 0; }) ? 1 : 0;
  }
}

} // namespace mien::model
