#pragma once
// What the pose evaluator's tests share: the fast path compared bit for bit with the plain loop,
// a random pose, and a face with its vertices in a random order (the evaluator's blocks then
// follow Morton order, not the arrays').

#include "model/pose/PoseEvaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>

namespace mien::testing
{

inline bool bitwiseEqual(const Eigen::Matrix3Xf& a, const Eigen::Matrix3Xf& b)
{
  return a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * 3 * static_cast<size_t>(a.cols())) == 0;
}

inline void expectSameAsReference(const model::Face& face, model::PoseEvaluator& evaluator,
                                  const model::PrimitiveValues& values)
{
  model::PosedFace fast;
  model::PosedFace reference;
  evaluator.evaluate(values, fast);
  model::PoseEvaluator::evaluateReference(face, values, reference);
  EXPECT_TRUE(bitwiseEqual(fast.positions, reference.positions));
  EXPECT_TRUE(bitwiseEqual(fast.normals, reference.normals));
  EXPECT_TRUE(bitwiseEqual(fast.leftEyePositions, reference.leftEyePositions));
  EXPECT_TRUE(bitwiseEqual(fast.rightEyeNormals, reference.rightEyeNormals));
}

// Each primitive, with a chance of 0.7, somewhere in its usual range (the rest at their defaults,
// so that blocks switch between moved and unmoved from pose to pose).
inline model::PrimitiveValues randomPose(const model::PrimitiveSet& set, std::mt19937& rng)
{
  model::PrimitiveValues values = set.defaults();
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int i = 0; i < set.size(); ++i)
  {
    if (unit(rng) < 0.3f)
    {
      continue;
    }
    const model::PrimitiveInfo& p = set[i];
    values[static_cast<size_t>(i)] = p.usualMin + (p.usualMax - p.usualMin) * unit(rng);
  }
  return values;
}

// The same face with its vertices in a random order: its triangles, tags and wrinkles renumbered.
inline model::Face shuffled(const model::Face& face, unsigned seed)
{
  const int n = face.mesh.vertexCount();
  std::vector<int> newIndex(static_cast<size_t>(n));
  std::iota(newIndex.begin(), newIndex.end(), 0);
  std::shuffle(newIndex.begin(), newIndex.end(), std::mt19937(seed));
  Eigen::Matrix3Xf p(3, n);
  for (int v = 0; v < n; ++v)
  {
    p.col(newIndex[static_cast<size_t>(v)]) = face.mesh.restPositions().col(v);
  }
  Eigen::Matrix3Xi t = face.mesh.triangles();
  for (Eigen::Index i = 0; i < t.size(); ++i)
  {
    t.data()[i] = newIndex[static_cast<size_t>(t.data()[i])];
  }
  model::Face result = face;
  result.mesh = model::TriangleMesh(std::move(p), std::move(t));
  const auto renumber = [&](std::vector<int>& vertices) {
    for (int& v : vertices)
    {
      v = newIndex[static_cast<size_t>(v)];
    }
  };
  for (model::Tag& tag : result.tags.tags())
  {
    renumber(tag.vertices);
  }
  for (model::Wrinkle& w : result.rig.wrinkles)
  {
    renumber(w.vertices);
  }
  return result;
}

} // namespace mien::testing
