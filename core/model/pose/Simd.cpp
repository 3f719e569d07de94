// The run-time choice of the evaluator's vector width (see Simd.h).
#include "model/pose/Simd.h"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace mien::model
{
namespace
{

SimdLevel initialLevel()
{
  const char* forced = std::getenv("MIEN_SIMD");
  if (forced != nullptr && std::strcmp(forced, "sse") == 0)
  {
    return SimdLevel::Sse;
  }
  return avx2Supported() ? SimdLevel::Avx2 : SimdLevel::Sse;
}

std::atomic<SimdLevel>& level()
{
  static std::atomic<SimdLevel> chosen{initialLevel()};
  return chosen;
}

} // namespace

bool avx2Supported()
{
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
#else
  return false;
#endif
}

SimdLevel simdLevel()
{
  return level().load(std::memory_order_relaxed);
}

bool setSimdLevel(SimdLevel wanted)
{
  if (wanted == SimdLevel::Avx2 && !avx2Supported())
  {
    return false;
  }
  level().store(wanted, std::memory_order_relaxed);
  return true;
}

const char* simdLevelName(SimdLevel l)
{
  return l == SimdLevel::Avx2 ? "avx2" : "sse";
}

} // namespace mien::model
