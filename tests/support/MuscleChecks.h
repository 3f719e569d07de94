#pragma once
// What the hand-worked muscle tests share: a point moved by one muscle's kernel, and a
// comparison to the value worked out by hand.

#include "model/rig/MuscleKernels.h"

#include <gtest/gtest.h>

namespace mien::testing
{

// Where `p` goes when muscle `m` contracts by `k` (its kernel's displace(), as every path calls).
inline Eigen::Vector3f displaced(const model::Muscle& m, float k, Eigen::Vector3f p)
{
  model::displace(model::muscleKernel(m, k), p.data());
  return p;
}

inline void expectNear(const Eigen::Vector3f& got, const Eigen::Vector3f& expected)
{
  EXPECT_LT((got - expected).norm(), 1e-6f) << "got " << got.transpose() << ", expected " << expected.transpose();
}

} // namespace mien::testing
