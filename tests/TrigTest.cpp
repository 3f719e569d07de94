// The pose's shared sine and cosine (model/base/Trig.h): close to the exact values over the range
// the pose uses, and the evaluator's eight-lane twins (model/pose/VectorTrig.h) give the same bits.

#include "model/base/Trig.h"
#include "model/pose/Simd.h"
#include "model/pose/VectorTrig.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace mien::model
{
namespace
{

// |got - exact| in units of the last place of the float nearest to exact.
double ulps(float got, double exact)
{
  const float nearest = std::fabs(static_cast<float>(exact));
  const double ulp = std::nextafter(nearest, std::numeric_limits<float>::infinity()) - nearest;
  return std::fabs(static_cast<double>(got) - exact) / ulp;
}

// Every `stride`th float in [0, limit] and its negative, and the ends.
std::vector<float> samples(float limit, std::uint32_t stride)
{
  std::vector<float> xs;
  for (std::uint32_t bits = 0; bits <= std::bit_cast<std::uint32_t>(limit); bits += stride)
  {
    const float x = std::bit_cast<float>(bits);
    xs.push_back(x);
    xs.push_back(-x);
  }
  xs.push_back(limit);
  xs.push_back(-limit);
  return xs;
}

// Within 1.52 ulp of the exact value for |x| ≤ trigLimit (= 4: the fall-offs' arguments are in
// [0, π/2], a tag's turn up to 229°); some 2.5 million arguments of each range, and every float of
// [3.5, 4] (where the sine's worst, 1.515 ulp at 3.655, lies).
TEST(Trig, WithinTheStatedUlpOfTheExactValue)
{
  for (const auto& [limit, bound] : {std::pair{std::numbers::pi_v<float> / 2.0f, 1.52}, std::pair{trigLimit, 1.52}})
  {
    SCOPED_TRACE(limit);
    double worstSin = 0.0;
    double worstCos = 0.0;
    for (const float x : samples(limit, 877))
    {
      const SinCos sc = sinCos(x);
      worstSin = std::max(worstSin, ulps(sc.sin, std::sin(static_cast<double>(x))));
      worstCos = std::max(worstCos, ulps(sc.cos, std::cos(static_cast<double>(x))));
      ASSERT_EQ(std::bit_cast<std::uint32_t>(cosine(x)), std::bit_cast<std::uint32_t>(sc.cos)) << x;
    }
    EXPECT_LE(worstSin, bound);
    EXPECT_LE(worstCos, bound);
  }
  double worst = 0.0;
  for (float x = 3.5f; x <= trigLimit; x = std::nextafter(x, trigLimit + 1.0f))
  {
    const SinCos sc = sinCos(x);
    worst =
      std::max({worst, ulps(sc.sin, std::sin(static_cast<double>(x))), ulps(sc.cos, std::cos(static_cast<double>(x)))});
  }
  EXPECT_LE(worst, 1.52);
}

TEST(Trig, BeyondTheLimitAndForNaNTheLibrarysOwn)
{
  for (const float x : {trigLimit * 1.5f, -1000.0f, 1e30f})
  {
    EXPECT_EQ(sinCos(x).sin, std::sin(x)) << x;
    EXPECT_EQ(sinCos(x).cos, std::cos(x)) << x;
    EXPECT_EQ(cosine(x), std::cos(x)) << x;
  }
  EXPECT_TRUE(std::isnan(sinCos(std::numeric_limits<float>::quiet_NaN()).sin));
  EXPECT_TRUE(std::isnan(sinCos(std::numeric_limits<float>::infinity()).cos));
  EXPECT_EQ(sinCos(-0.0f).sin, 0.0f);
  EXPECT_EQ(sinCos(0.0f).cos, 1.0f);
}

#if MIEN_HAVE_AVX2
MIEN_TARGET_AVX2 void lanes(const float* x, float* s, float* c, float* c2)
{
  __m256 vs, vc;
  detail::sinCos8(_mm256_loadu_ps(x), vs, vc);
  _mm256_storeu_ps(s, vs);
  _mm256_storeu_ps(c, vc);
  _mm256_storeu_ps(c2, detail::cosine8(_mm256_loadu_ps(x)));
}
#endif

TEST(Trig, EightLanesGiveTheScalarBits)
{
#if MIEN_HAVE_AVX2
  if (!avx2Supported())
  {
    GTEST_SKIP() << "no AVX2 here";
  }
  std::vector<float> xs = samples(8.0f, 997);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> wide(-2.0f * trigLimit, 2.0f * trigLimit);
  for (int i = 0; i < 200000; ++i)
  {
    xs.push_back(wide(rng));
  }
  for (const float x : {0.0f, -0.0f, trigLimit, -trigLimit, std::nextafter(trigLimit, 1e9f),
                        std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                        std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::denorm_min()})
  {
    xs.push_back(x);
  }
  while (xs.size() % 8 != 0)
  {
    xs.push_back(1.0f);
  }
  for (size_t i = 0; i < xs.size(); i += 8)
  {
    float s[8], c[8], c2[8];
    lanes(xs.data() + i, s, c, c2);
    for (size_t j = 0; j < 8; ++j)
    {
      const float x = xs[i + j];
      const SinCos sc = sinCos(x);
      ASSERT_EQ(std::bit_cast<std::uint32_t>(s[j]), std::bit_cast<std::uint32_t>(sc.sin)) << x;
      ASSERT_EQ(std::bit_cast<std::uint32_t>(c[j]), std::bit_cast<std::uint32_t>(sc.cos)) << x;
      ASSERT_EQ(std::bit_cast<std::uint32_t>(c2[j]), std::bit_cast<std::uint32_t>(cosine(x))) << x;
    }
  }
#else
  GTEST_SKIP() << "no AVX2 in this build";
#endif
}

} // namespace
} // namespace mien::model
