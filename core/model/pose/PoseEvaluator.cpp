// The pose evaluator: its precomputed blocks and patches, and evaluate() in its steps (muscles
// block by block, tags, triangle cross products, vertex normals, then the rigid eyes and head).
// The steps' inner work lives beside it: RigidTransforms (tags, eyes, head), MuscleLanes (the
// muscles' SIMD lanes), NormalBatch (normals four at a time), BlockOrder (Morton blocks).
#include "model/pose/PoseEvaluator.h"

#include "model/pose/BlockOrder.h"
#include "model/pose/CostSplit.h"
#include "model/pose/HingeTurn.h"
#include "model/pose/MuscleLanes.h"
#include "model/pose/NormalBatch.h"
#include "model/pose/RigidTransforms.h"
#include "model/pose/Wrinkles.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>
#include <variant>

namespace mien::model
{

using detail::activeKernels;
using detail::chooseBlockOrder;
using detail::fadeHeadTurn;
using detail::Fixed;
using detail::fixedValues;
using detail::headRotation;
using detail::HingeTurn;
using detail::hingeTurn;
using detail::NormalBatch;
using detail::poseEyes;
using detail::poseEyesAndHead;
using detail::rotateColumns;
using detail::rotateColumnsWide;
using detail::rotateTag;
using detail::sumCrosses;
using detail::triangleCrosses;

int PoseEvaluator::blockEnd(int b) const
{
  return std::min(static_cast<int>(order_.size()), (b + 1) * blockSize);
}

int PoseEvaluator::patchEnd(int p) const
{
  return std::min(static_cast<int>(order_.size()), (p + 1) * patchSize);
}

PoseEvaluator::PoseEvaluator(const Face& face)
  : face_(face)
{
  const TriangleMesh& mesh = face.mesh;
  const int n = mesh.vertexCount();
  blockCount_ = (n + blockSize - 1) / blockSize;
  order_ = chooseBlockOrder(mesh.restPositions());
  identityOrder_ = std::is_sorted(order_.begin(), order_.end()); // a permutation: sorted is identity
  patchCount_ = (n + patchSize - 1) / patchSize;
  patchOf_.resize(static_cast<size_t>(n));
  restBoxes_.resize(static_cast<size_t>(blockCount_));
  for (int i = 0; i < n; ++i)
  {
    const int v = order_[static_cast<size_t>(i)];
    patchOf_[static_cast<size_t>(v)] = i / patchSize;
    restBoxes_[static_cast<size_t>(i / blockSize)].extend(mesh.restPositions().col(v));
  }
  blockCost_.assign(static_cast<size_t>(blockCount_), 1.0f); // the first evaluation: runs of equal length
  patchCost_.assign(static_cast<size_t>(patchCount_), 1.0f);
  updateMuscleShares();
  buildNormalDependencies();
  buildPatchTriangles();
  // One column more than the mesh: triangleCrosses reads a float past a corner's xyz.
  posed_.setZero(3, n + 1);
  posed_.leftCols(n) = mesh.restPositions();
}

void PoseEvaluator::updateMuscleShares()
{
  const Tag* hold = face_.tags.find(tagnames::muscleHold);
  if (!heldOffsets_.empty() && (hold == nullptr ? !holdSeen_ : holdSeen_ && *holdSeen_ == *hold))
  {
    return;
  }
  holdSeen_ = hold == nullptr ? std::nullopt : std::optional<Tag>(*hold);
  const int n = face_.mesh.vertexCount();
  std::vector<float> share(static_cast<size_t>(n), 1.0f);
  for (const MuscleShare& s : muscleShares(face_, hold))
  {
    share[static_cast<size_t>(s.vertex)] = s.share;
  }
  heldOffsets_.assign(1, 0);
  heldInBlock_.clear();
  heldShare_.clear();
  for (int b = 0; b < blockCount_; ++b)
  {
    for (int i = blockBegin(b); i < blockEnd(b); ++i)
    {
      const float s = share[static_cast<size_t>(order_[static_cast<size_t>(i)])];
      if (s < 1.0f)
      {
        heldInBlock_.push_back(static_cast<std::uint16_t>(i - blockBegin(b)));
        heldShare_.push_back(s);
      }
    }
    heldOffsets_.push_back(static_cast<int>(heldInBlock_.size()));
  }
}

void PoseEvaluator::updateWrinkles(const PrimitiveValues& values)
{
  if (wrinkleOffsets_.empty() || wrinklesSeen_ != face_.rig.wrinkles)
  {
    detail::checkWrinkles(face_.rig, face_.mesh.vertexCount()); // before anything is indexed by them
    wrinklesSeen_ = face_.rig.wrinkles;
    placeWrinkles();
  }
  // The muscles named may have moved in the rig's order since (a reorder is not a new wrinkle).
  wrinkleContraction_ = detail::wrinkleContractions(face_.rig, values);
}

void PoseEvaluator::placeWrinkles()
{
  std::vector<int> placeOf(order_.size()); // each vertex's place in the block order
  for (size_t i = 0; i < order_.size(); ++i)
  {
    placeOf[static_cast<size_t>(order_[i])] = static_cast<int>(i);
  }
  // Bucketed by block in the rig's order of wrinkles, each wrinkle's in its own order: a vertex's
  // offsets add up in the plain loop's order.
  std::vector<std::vector<WrinkleEntry>> byBlock(static_cast<size_t>(blockCount_));
  for (size_t w = 0; w < wrinklesSeen_.size(); ++w)
  {
    const Wrinkle& wrinkle = wrinklesSeen_[w];
    for (size_t k = 0; k < wrinkle.vertices.size(); ++k)
    {
      const int place = placeOf[static_cast<size_t>(wrinkle.vertices[k])];
      byBlock[static_cast<size_t>(place / blockSize)].push_back(
        {static_cast<std::uint16_t>(place % blockSize), static_cast<int>(w), wrinkle.depths[k]});
    }
  }
  wrinkleOffsets_.assign(1, 0);
  wrinkleEntries_.clear();
  for (const std::vector<WrinkleEntry>& entries : byBlock)
  {
    wrinkleEntries_.insert(wrinkleEntries_.end(), entries.begin(), entries.end());
    wrinkleOffsets_.push_back(static_cast<int>(wrinkleEntries_.size()));
  }
}

void PoseEvaluator::buildNormalDependencies()
{
  const TriangleMesh& mesh = face_.mesh;
  // Patch p's normals depend on the positions of every vertex sharing a triangle with it.
  std::vector<std::vector<int>> deps(static_cast<size_t>(patchCount_));
  const Eigen::Matrix3Xi& tris = mesh.triangles();
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    for (int a = 0; a < 3; ++a)
    {
      for (int b = 0; b < 3; ++b)
      {
        deps[static_cast<size_t>(patchOf_[static_cast<size_t>(tris(a, t))])].push_back(
          patchOf_[static_cast<size_t>(tris(b, t))]);
      }
    }
  }
  depOffsets_.push_back(0);
  for (auto& list : deps)
  {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    normalDeps_.insert(normalDeps_.end(), list.begin(), list.end());
    depOffsets_.push_back(static_cast<int>(normalDeps_.size()));
  }
  patchMoved_.assign(static_cast<size_t>(patchCount_), 0);
}

void PoseEvaluator::buildPatchTriangles()
{
  const TriangleMesh& mesh = face_.mesh;
  const Eigen::Matrix3Xi& tris = mesh.triangles();
  const std::vector<int>& vtOffsets = mesh.vertexTriangleOffsets();
  const std::vector<int>& vtTriangles = mesh.vertexTriangles();
  std::vector<int> localOf(static_cast<size_t>(mesh.triangleCount()), -1);
  std::vector<int> local;
  patchTriangleOffsets_.assign(1, 0);
  vertexSlots_.clear();
  vertexSlotOffsets_.clear();
  slotCounts_.clear();
  for (int p = 0; p < patchCount_; ++p)
  {
    local.clear();
    for (const int* v = order_.data() + patchBegin(p); v != order_.data() + patchEnd(p); ++v)
    {
      local.insert(local.end(), vtTriangles.begin() + vtOffsets[static_cast<size_t>(*v)],
                   vtTriangles.begin() + vtOffsets[static_cast<size_t>(*v) + 1]);
    }
    std::sort(local.begin(), local.end());
    local.erase(std::unique(local.begin(), local.end()), local.end());
    for (size_t i = 0; i < local.size(); ++i)
    {
      const int t = local[i];
      localOf[static_cast<size_t>(t)] = static_cast<int>(i);
      for (int a = 0; a < 3; ++a)
      {
        patchCorners_.push_back(tris(a, t));
      }
    }
    if (local.size() > 65535)
    {
      throw std::length_error("a patch's vertices have more than 65535 triangles round them");
    }
    vertexSlotOffsets_.push_back(static_cast<int>(vertexSlots_.size()));
    for (const int* v = order_.data() + patchBegin(p); v != order_.data() + patchEnd(p); ++v)
    {
      const int valence = vtOffsets[static_cast<size_t>(*v) + 1] - vtOffsets[static_cast<size_t>(*v)];
      slotCounts_.push_back(static_cast<std::uint16_t>(valence)); // at most the patch's slots
      for (int i = vtOffsets[static_cast<size_t>(*v)]; i < vtOffsets[static_cast<size_t>(*v) + 1]; ++i)
      {
        vertexSlots_.push_back(
          static_cast<std::uint16_t>(localOf[static_cast<size_t>(vtTriangles[static_cast<size_t>(i)])]));
      }
    }
    patchTriangleOffsets_.push_back(static_cast<int>(patchCorners_.size() / 3));
    maxPatchTriangles_ = std::max(maxPatchTriangles_, static_cast<int>(local.size()));
  }
}

void PoseEvaluator::evaluate(const PrimitiveValues& values, PosedFace& out)
{
  const Face& face = face_;
  const Fixed fixed = fixedValues(face, values);
  const TriangleMesh& mesh = face.mesh;
  const int n = mesh.vertexCount();
  const std::vector<AnyMuscleKernel> kernels = activeKernels(face.rig, values);
  updateMuscleShares();
  updateWrinkles(values);
  out.positions.resize(3, n);
  out.normals.resize(3, n);
  const std::optional<Eigen::Matrix3f> head = headRotation(fixed);
  const std::array<std::optional<HingeTurn>, 3> hinges{hingeTurn(face, face.rig.jaw, fixed.jaw),
                                                       hingeTurn(face, face.rig.leftEyelid, fixed.leftEyelid),
                                                       hingeTurn(face, face.rig.rightEyelid, fixed.rightEyelid)};
  HingeTurns turns{};
  bool inOrder = identityOrder_;
  for (size_t t = 0; t < hinges.size(); ++t)
  {
    turns[t] = hinges[t] ? &*hinges[t] : nullptr;
    inOrder = inOrder && (turns[t] == nullptr || inBlockOrder(turns[t]->tag->vertices));
  }

  // 1 and 2 in one pass over the blocks: each vertex's muscles, jaw and lids act in the rig's
  // order on that vertex alone, so a block can take them all before the next block, finding its
  // tags' entries by their vertices' order. One parallel step instead of four, and no flags per
  // vertex from the tags' passes.
  if (inOrder)
  {
    evaluateBlocks(kernels, turns);
    writeOutput(head, out);
    fadeHeadTurn(face, fixed, out);
    poseEyes(face, fixed, out);
    return;
  }

  // 1. Muscles, in order, block by block, on the unturned positions (posed_); each block first
  // puts back to rest what the previous evaluation moved in it. Small tasks (simple_partitioner):
  // on a loaded machine a thread may be descheduled in the middle of its task, and what it holds
  // no other thread can take.
  tbb::parallel_for(
    tbb::blocked_range<int>(0, blockCount_, 4),
    [&](const tbb::blocked_range<int>& range) {
      for (int b = range.begin(); b != range.end(); ++b)
      {
        restoreBlock(b);
        displaceBlock(b, kernels);
      }
    },
    tbb::simple_partitioner());

  // 2. Jaw and eyelids, in the rig's order; they flag the vertices and patches they move.
  for (const auto& [hinge, degrees] :
       {std::pair{&face.rig.jaw, fixed.jaw}, std::pair{&face.rig.leftEyelid, fixed.leftEyelid},
        std::pair{&face.rig.rightEyelid, fixed.rightEyelid}})
  {
    rotateTag<true>(face, *hinge, degrees, posed_, patchOf_.data(), patchMoved_.data());
  }

  // 3. Every vertex's position and normal, turned with the head, the normals new where something
  // near moved (the rest normals are exact elsewhere).
  writeOutput(head, out);
  fadeHeadTurn(face, fixed, out); // the neck's band, when the face's turn fades down it

  // 4. The eyes about their centres, then with the head about the neck.
  poseEyes(face, fixed, out);
}

// Patch b's normals may change: a patch sharing a triangle with it moved.
bool PoseEvaluator::nearMoved(int b) const
{
  const auto depsBegin = normalDeps_.begin() + depOffsets_[static_cast<size_t>(b)];
  const auto depsEnd = normalDeps_.begin() + depOffsets_[static_cast<size_t>(b) + 1];
  return std::any_of(depsBegin, depsEnd, [&](int d) { return patchMoved_[static_cast<size_t>(d)] != 0; });
}

// Step 3, patch by patch: positions (turned about the neck), then the normals: in a patch far from
// every moved one the rest normals (turned); in a patch near a moved one new normals: the cross
// products of the triangles round its vertices (into a buffer that stays in the first-level
// cache), the vertex sums in the order of TriangleMesh::vertexNormal, normalised (and turned) together so that the square roots and
// divisions run four or eight to a register (IEEE square roots and quotients are exact in every
// lane, so the bits are those of TriangleMesh::normalFromSum and rotateColumns). A triangle
// with no moved corner gets its rest cross again, the same number.
void PoseEvaluator::writeOutput(const std::optional<Eigen::Matrix3f>& head, PosedFace& out)
{
  const TriangleMesh& mesh = face_.mesh;
  const Eigen::Vector3f& pivot = face_.rig.neckPivot;
  detail::forEachRunByCost(patchCost_, patchBounds_, [&](const tbb::blocked_range<int>& range) {
    NormalBatch batch;
    thread_local std::vector<float, Eigen::aligned_allocator<float>> crosses; // no allocation per task
    if (crosses.size() < 4 * static_cast<size_t>(maxPatchTriangles_))
    {
      crosses.resize(4 * static_cast<size_t>(maxPatchTriangles_));
    }
    alignas(32) float from[3 * patchSize];
    alignas(32) float to[3 * patchSize];
    for (int b = range.begin(); b != range.end(); ++b)
    {
      const int first = patchBegin(b);
      const int count = patchEnd(b) - first;
      const int* vertices = order_.data() + first;
      // Turns (or copies) `count` columns of src into dst, through buffers when the patch is not a run.
      const auto write = [&](const Eigen::Matrix3Xf& src, Eigen::Matrix3Xf& dst, const Eigen::Vector3f& centre) {
        if (identityOrder_)
        {
          if (head)
          {
            rotateColumnsWide(*head, centre, src.col(first).data(), dst.col(first).data(), count);
          }
          else
          {
            dst.middleCols(first, count) = src.middleCols(first, count);
          }
          return;
        }
        for (int i = 0; i < count; ++i)
        {
          std::copy_n(src.col(vertices[i]).data(), 3, from + 3 * i);
        }
        if (head)
        {
          rotateColumnsWide(*head, centre, from, to, count);
        }
        else
        {
          std::copy_n(from, 3 * count, to);
        }
        for (int i = 0; i < count; ++i)
        {
          std::copy_n(to + 3 * i, 3, dst.col(vertices[i]).data());
        }
      };
      write(posed_, out.positions, pivot);
      if (!nearMoved(b))
      {
        write(mesh.restNormals(), out.normals, Eigen::Vector3f::Zero());
        patchCost_[static_cast<size_t>(b)] = static_cast<float>(count);
        continue;
      }
      const int firstTriangle = patchTriangleOffsets_[static_cast<size_t>(b)];
      // What the split weighs (CostSplit.h), in the blocks' units (PoseBlocks.cpp): a patch far
      // from what moved one a vertex (its positions and rest normals turned); near, the sums and
      // normalising three a vertex and the positions' turn one, and one a triangle's cross.
      patchCost_[static_cast<size_t>(b)] =
        static_cast<float>(4 * count + patchTriangleOffsets_[static_cast<size_t>(b) + 1] - firstTriangle);
      triangleCrosses(posed_.data(), patchCorners_.data() + 3 * static_cast<size_t>(firstTriangle),
                      patchTriangleOffsets_[static_cast<size_t>(b) + 1] - firstTriangle, crosses.data());
      sumCrosses(crosses.data(), vertexSlots_.data() + vertexSlotOffsets_[static_cast<size_t>(b)],
                 slotCounts_.data() + first, vertices, count, batch);
      batch.normalise(head);
      if (identityOrder_)
      {
        batch.storeRun(out.normals.col(first).data()); // the lanes of no length are put right below
        if (batch.allHaveLength())                     // the usual case: nothing to put right, no loop over the lanes
        {
          continue;
        }
      }
      for (int i = 0; i < batch.count; ++i)
      {
        const int v = batch.vertex[static_cast<size_t>(i)];
        float* normal = out.normals.col(v).data();
        if (batch.length[static_cast<size_t>(i)] > 0.0f)
        {
          if (identityOrder_)
          {
            continue;
          }
          normal[0] = batch.x[static_cast<size_t>(i)];
          normal[1] = batch.y[static_cast<size_t>(i)];
          normal[2] = batch.z[static_cast<size_t>(i)];
        }
        else if (head) // no area round it: the rest normal, turned (normalFromSum's fallback)
        {
          rotateColumns(*head, Eigen::Vector3f::Zero(), mesh.restNormals().col(v).data(), normal, 1);
        }
        else
        {
          std::copy_n(mesh.restNormals().col(v).data(), 3, normal);
        }
      }
    }
  });
}

void PoseEvaluator::evaluateReference(const Face& face, const PrimitiveValues& values, PosedFace& out)
{
  const Fixed fixed = fixedValues(face, values);
  const TriangleMesh& mesh = face.mesh;
  out.positions = mesh.restPositions();
  const std::vector<MuscleShare> shares = muscleShares(face);
  std::vector<char> moves(static_cast<size_t>(mesh.vertexCount()), 1);
  for (const MuscleShare& s : shares)
  {
    moves[static_cast<size_t>(s.vertex)] = s.share > 0.0f ? 1 : 0;
  }
  for (const AnyMuscleKernel& anyKernel : activeKernels(face.rig, values))
  {
    // The kind is chosen once per muscle, not per vertex: the plain loop stays as plain as it was.
    std::visit(
      [&](const auto& kernel) {
        for (int v = 0; v < mesh.vertexCount(); ++v)
        {
          if (moves[static_cast<size_t>(v)] != 0)
          {
            kernel.displace(out.positions.col(v).data());
          }
        }
      },
      anyKernel);
  }
  for (const MuscleShare& s : shares) // the held vertices drawn back towards rest, before the tags
  {
    if (s.share > 0.0f)
    {
      float* p = out.positions.col(s.vertex).data();
      drawBack(mesh.restPositions().col(s.vertex).data(), s.share, p[0], p[1], p[2]);
    }
  }
  detail::checkWrinkles(face.rig, mesh.vertexCount());
  const std::vector<float> contractions = detail::wrinkleContractions(face.rig, values);
  for (size_t w = 0; w < contractions.size(); ++w) // the wrinkles, in order, where the muscles left the skin
  {
    const Wrinkle& wrinkle = face.rig.wrinkles[w];
    for (size_t k = 0; k < wrinkle.vertices.size() && contractions[w] != 0.0f; ++k)
    {
      const int v = wrinkle.vertices[k];
      float* p = out.positions.col(v).data();
      detail::wrinkleVertex(contractions[w], wrinkle.depths[k], mesh.restNormals().col(v).data(), p[0], p[1], p[2]);
    }
  }
  rotateTag<false>(face, face.rig.jaw, fixed.jaw, out.positions);
  rotateTag<false>(face, face.rig.leftEyelid, fixed.leftEyelid, out.positions);
  rotateTag<false>(face, face.rig.rightEyelid, fixed.rightEyelid, out.positions);
  mesh.computeVertexNormals(out.positions, out.normals);
  poseEyesAndHead(face, fixed, out, false, false);
  fadeHeadTurn(face, fixed, out);
}

} // namespace mien::model
