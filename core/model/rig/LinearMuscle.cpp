#include "model/rig/LinearMuscle.h"

namespace mien::model
{

const char* sideName(Side side)
{
  switch (side)
  {
    case Side::Left: return "left";
    case Side::Right: return "right";
    case Side::Centre: break;
  }
  return "centre";
}

} // namespace mien::model
