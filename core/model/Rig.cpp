#include "Rig.h"

namespace mien
{

int Rig::findMuscle(const std::string& name) const
{
  for (size_t i = 0; i < muscles.size(); ++i)
  {
    if (muscles[i].name == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

} // namespace mien
