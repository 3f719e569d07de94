#include "model/document/Document.h"

namespace mien::model
{

const Clip* Document::findClip(const std::string& name) const
{
  for (const Clip& clip : clips)
  {
    if (clip.name == name)
    {
      return &clip;
    }
  }
  return nullptr;
}

} // namespace mien::model
