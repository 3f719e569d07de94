// The pose evaluator: its precomputed blocks and patches, and evaluate() in its steps (muscles
// block by block, tags, triangle cross products, vertex normals, then the rigid eyes and head).
// The steps' inner work lives beside it: RigidTransforms (tags, eyes, head), MuscleLanes (the
// muscles' SIMD lanes), NormalBatch (normals four at a time), BlockOrder (Morton blocks).
#include "model/pose/PoseEvaluator.h"

#include "model/pose/BlockOrder.h"
#include "model/pose/MuscleLanes.h"
#include "model/pose/NormalBatch.h"
#include "model/pose/RigidTransforms.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <type_traits>
#include <utility>
#include <variant>

namespace mien::model
{

using detail::activeKernels;
using detail::chooseBlockOrder;
using detail::copyColumns;
using detail::displaceRun;
using detail::Fixed;
using detail::fixedValues;
using detail::headRotation;
using detail::NormalBatch;
using detail::poseEyesAndHead;
using detail::rotateColumns;
using detail::rotateTag;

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
  buildNormalDependencies();
  buildOwnedTriangles();
  crosses_ = mesh.restTriangleCrosses();
  triangleMoved_.assign(static_cast<size_t>(mesh.triangleCount()), 0);
  vertexMoved_.assign(static_cast<size_t>(n), 0);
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

void PoseEvaluator::buildOwnedTriangles()
{
  const TriangleMesh& mesh = face_.mesh;
  const Eigen::Matrix3Xi& tris = mesh.triangles();
  ownedOffsets_.assign(static_cast<size_t>(patchCount_) + 1, 0);
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    ++ownedOffsets_[static_cast<size_t>(patchOf_[static_cast<size_t>(tris(0, t))]) + 1];
  }
  for (int p = 0; p < patchCount_; ++p)
  {
    ownedOffsets_[static_cast<size_t>(p) + 1] += ownedOffsets_[static_cast<size_t>(p)];
  }
  ownedTriangles_.resize(static_cast<size_t>(mesh.triangleCount()));
  std::vector<int> fill(ownedOffsets_.begin(), ownedOffsets_.end() - 1);
  for (int t = 0; t < mesh.triangleCount(); ++t)
  {
    ownedTriangles_[static_cast<size_t>(fill[static_cast<size_t>(patchOf_[static_cast<size_t>(tris(0, t))])]++)] = t;
  }
  ownedPosed_.assign(static_cast<size_t>(patchCount_), 0);
}

void PoseEvaluator::evaluate(const PrimitiveValues& values, PosedFace& out)
{
  const Face& face = face_;
  const Fixed fixed = fixedValues(face, values);
  const TriangleMesh& mesh = face.mesh;
  const int n = mesh.vertexCount();
  const std::vector<AnyMuscleKernel> kernels = activeKernels(face.rig, values);
  out.positions.resize(3, n);
  out.normals.resize(3, n);
  // Contiguous copies of the rest state first (as fast as memcpy); the blocks then revisit only
  // the vertices that something may move.
  // The head's rotation is applied to the normals as they are written (it is the last step).
  const std::optional<Eigen::Matrix3f> head = headRotation(fixed);
  copyColumns(mesh.restPositions(), out.positions);
  copyColumns(mesh.restNormals(), out.normals, head);
  std::fill(vertexMoved_.begin(), vertexMoved_.end(), 0);

  // 1. Muscles, in order, block by block.
  tbb::parallel_for(tbb::blocked_range<int>(0, blockCount_, 2), [&](const tbb::blocked_range<int>& range) {
    for (int b = range.begin(); b != range.end(); ++b)
    {
      displaceBlock(b, kernels, out);
    }
  });

  // 2. Jaw and eyelids, in the rig's order; then the patches they touched are flagged from the
  // vertex flags (a pass over patches rather than over the tags, so it runs in parallel).
  bool tagsMoved = false;
  for (const auto& [hinge, degrees] :
       {std::pair{&face.rig.jaw, fixed.jaw}, std::pair{&face.rig.leftEyelid, fixed.leftEyelid},
        std::pair{&face.rig.rightEyelid, fixed.rightEyelid}})
  {
    tagsMoved |= rotateTag<true>(face, *hinge, degrees, out.positions, vertexMoved_.data()) != nullptr;
  }
  if (tagsMoved)
  {
    flagTagPatches();
  }

  // 3. Normals where something near moved; elsewhere the rest normals copied above are exact.
  refreshCrosses(out);
  refreshNormals(head, out);

  // 4. Eyes about their centres, then the head about the neck, rigidly (normals rotate too).
  poseEyesAndHead(face, fixed, out, true, true);
}

// Step 1 for block b: every muscle that may reach it, in order; then its patches' moved flags.
// Linear muscles on a block that is a run of the arrays go four vertices at a time; the other
// kinds (and Morton-ordered blocks) vertex by vertex through the same kernel.
void PoseEvaluator::displaceBlock(int b, const std::vector<AnyMuscleKernel>& kernels, PosedFace& out)
{
  const int* begin = order_.data() + blockBegin(b);
  const int* end = order_.data() + blockEnd(b);
  Eigen::AlignedBox3f box = restBoxes_[static_cast<size_t>(b)];
  bool blockMoved = false;
  for (const AnyMuscleKernel& anyKernel : kernels)
  {
    const bool any = std::visit(
      [&](const auto& kernel) {
        if (!kernel.mayReach(box))
        {
          return false;
        }
        if constexpr (std::is_same_v<std::decay_t<decltype(kernel)>, MuscleKernel>)
        {
          if (identityOrder_)
          {
            return displaceRun(kernel, out.positions.data(), blockBegin(b), blockEnd(b), vertexMoved_.data());
          }
        }
        bool moved = false;
        for (const int* v = begin; v != end; ++v)
        {
          if (kernel.displace(out.positions.col(*v).data()))
          {
            vertexMoved_[static_cast<size_t>(*v)] = 1;
            moved = true;
          }
        }
        return moved;
      },
      anyKernel);
    if (any) // later muscles test against where the vertices are now
    {
      blockMoved = true;
      box.setEmpty();
      for (const int* v = begin; v != end; ++v)
      {
        box.extend(out.positions.col(*v));
      }
    }
  }
  for (int p = blockBegin(b) / patchSize; p * patchSize < blockEnd(b); ++p)
  {
    const int* first = order_.data() + patchBegin(p);
    const int* last = order_.data() + patchEnd(p);
    patchMoved_[static_cast<size_t>(p)] =
      blockMoved && std::any_of(first, last, [&](int v) { return vertexMoved_[static_cast<size_t>(v)] != 0; });
  }
}

// Step 2's patch flags: a patch moved when the muscles moved it or a tag moved one of its vertices.
void PoseEvaluator::flagTagPatches()
{
  tbb::parallel_for(tbb::blocked_range<int>(0, patchCount_, 64), [&](const tbb::blocked_range<int>& range) {
    for (int p = range.begin(); p != range.end(); ++p)
    {
      const int* first = order_.data() + patchBegin(p);
      const int* last = order_.data() + patchEnd(p);
      patchMoved_[static_cast<size_t>(p)] = patchMoved_[static_cast<size_t>(p)] || std::any_of(first, last, [&](int v) {
                                              return vertexMoved_[static_cast<size_t>(v)] != 0;
                                            });
    }
  });
}

// Patch b's normals may change: a patch sharing a triangle with it moved.
bool PoseEvaluator::nearMoved(int b) const
{
  const auto depsBegin = normalDeps_.begin() + depOffsets_[static_cast<size_t>(b)];
  const auto depsEnd = normalDeps_.begin() + depOffsets_[static_cast<size_t>(b) + 1];
  return std::any_of(depsBegin, depsEnd, [&](int d) { return patchMoved_[static_cast<size_t>(d)] != 0; });
}

// Step 3a: the cross products of triangles near a moved block (those with no moved corner keep
// the rest value, which is the same number).
void PoseEvaluator::refreshCrosses(const PosedFace& out)
{
  const TriangleMesh& mesh = face_.mesh;
  const Eigen::Matrix3Xi& tris = mesh.triangles();
  tbb::parallel_for(tbb::blocked_range<int>(0, patchCount_, 16), [&](const tbb::blocked_range<int>& range) {
    for (int b = range.begin(); b != range.end(); ++b)
    {
      const bool posed = nearMoved(b);
      if (!posed && !ownedPosed_[static_cast<size_t>(b)])
      {
        continue;
      }
      ownedPosed_[static_cast<size_t>(b)] = posed ? 1 : 0;
      for (int i = ownedOffsets_[static_cast<size_t>(b)]; i < ownedOffsets_[static_cast<size_t>(b) + 1]; ++i)
      {
        const int t = ownedTriangles_[static_cast<size_t>(i)];
        const bool cornerMoved =
          posed && (vertexMoved_[static_cast<size_t>(tris(0, t))] | vertexMoved_[static_cast<size_t>(tris(1, t))] |
                    vertexMoved_[static_cast<size_t>(tris(2, t))]);
        if (cornerMoved)
        {
          crosses_.col(t) = mesh.triangleCross(out.positions, t);
        }
        else if (triangleMoved_[static_cast<size_t>(t)]) // moved last time: back to rest
        {
          crosses_.col(t) = mesh.restTriangleCrosses().col(t);
        }
        triangleMoved_[static_cast<size_t>(t)] = cornerMoved ? 1 : 0;
      }
    }
  });
}

// Step 3b: the vertex sums, in the same order as TriangleMesh::vertexNormal so that the result
// matches it bit for bit.
void PoseEvaluator::refreshNormals(const std::optional<Eigen::Matrix3f>& head, PosedFace& out)
{
  const TriangleMesh& mesh = face_.mesh;
  const std::vector<int>& vtOffsets = mesh.vertexTriangleOffsets();
  const std::vector<int>& vtTriangles = mesh.vertexTriangles();
  // A patch's new normals are summed first and then normalised (and turned with the head)
  // together, so the square roots and divisions run four to a register: IEEE square roots and
  // quotients are exact in every lane, so the bits are those of TriangleMesh::normalFromSum.
  tbb::parallel_for(tbb::blocked_range<int>(0, patchCount_, 16), [&](const tbb::blocked_range<int>& range) {
    NormalBatch batch;
    for (int b = range.begin(); b != range.end(); ++b)
    {
      if (!nearMoved(b))
      {
        continue;
      }
      batch.count = 0;
      for (const int* v = order_.data() + patchBegin(b); v != order_.data() + patchEnd(b); ++v)
      {
        const int* first = vtTriangles.data() + vtOffsets[static_cast<size_t>(*v)];
        const int* last = vtTriangles.data() + vtOffsets[static_cast<size_t>(*v) + 1];
        if (std::none_of(first, last, [&](int t) { return triangleMoved_[static_cast<size_t>(t)] != 0; }))
        {
          continue; // nothing around it moved: the (rotated) rest normal written above is exact
        }
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (const int* t = first; t != last; ++t)
        {
          sum += crosses_.col(*t);
        }
        batch.add(*v, sum);
      }
      batch.normalise(head);
      for (int i = 0; i < batch.count; ++i)
      {
        const int v = batch.vertex[static_cast<size_t>(i)];
        if (batch.length[static_cast<size_t>(i)] > 0.0f)
        {
          out.normals.col(v) = Eigen::Vector3f(batch.x[static_cast<size_t>(i)], batch.y[static_cast<size_t>(i)],
                                               batch.z[static_cast<size_t>(i)]);
        }
        else if (head) // no area around it: the rest normal, as normalFromSum falls back to it
        {
          rotateColumns(*head, Eigen::Vector3f::Zero(), mesh.restNormals().col(v).data(), out.normals.col(v).data(), 1);
        }
        else
        {
          out.normals.col(v) = mesh.restNormals().col(v);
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
  for (const AnyMuscleKernel& anyKernel : activeKernels(face.rig, values))
  {
    // The kind is chosen once per muscle, not per vertex: the plain loop stays as plain as it was.
    std::visit(
      [&](const auto& kernel) {
        for (int v = 0; v < mesh.vertexCount(); ++v)
        {
          kernel.displace(out.positions.col(v).data());
        }
      },
      anyKernel);
  }
  rotateTag<false>(face, face.rig.jaw, fixed.jaw, out.positions, nullptr);
  rotateTag<false>(face, face.rig.leftEyelid, fixed.leftEyelid, out.positions, nullptr);
  rotateTag<false>(face, face.rig.rightEyelid, fixed.rightEyelid, out.positions, nullptr);
  mesh.computeVertexNormals(out.positions, out.normals);
  poseEyesAndHead(face, fixed, out, false, false);
}

} // namespace mien::model
