#include "LinearMuscle.h"

namespace mien
{

const char* sideName(Side side)
{
  switch (side)
  {
    case Side::Left:
      return "left";
    case Side::Right:
      return "right";
    case Side::Centre:
      break;
  }
  return "centre";
}

} // namespace mien
