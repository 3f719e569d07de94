#include "model/pose/Wrinkles.h"

#include <stdexcept>

namespace mien::model::detail
{

std::vector<float> wrinkleContractions(const Rig& rig, const PrimitiveValues& values)
{
  const PrimitiveLayout layout(rig);
  std::vector<float> contractions;
  contractions.reserve(rig.wrinkles.size());
  for (const Wrinkle& w : rig.wrinkles)
  {
    const int m = rig.findMuscle(w.muscle); // a muscle deleted since the wrinkles were checked
    if (m < 0)
    {
      throw std::invalid_argument("wrinkle \"" + w.name + "\": the rig has no muscle \"" + w.muscle + "\"");
    }
    const float value = values[static_cast<size_t>(layout.ofMuscle(m))];
    contractions.push_back(value > 0.0f ? value : 0.0f);
  }
  return contractions;
}

void checkWrinkles(const Rig& rig, int vertexCount)
{
  if (const auto fault = wrinkleFault(rig, vertexCount))
  {
    throw std::invalid_argument(*fault);
  }
}

} // namespace mien::model::detail
