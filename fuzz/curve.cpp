// The curve reader (curveFromJson), reached as the project reader reaches it: JSON text parsed
// by parseJsonText, read through a JsonReader. A curve that loads must save (as the project
// writer saves it) and load back unchanged, and evaluate anywhere without trouble.

#include "FuzzSupport.h"
#include "model/animation/Clip.h"
#include "model/base/JsonReader.h"
#include "model/base/JsonText.h"

#include <cmath>
#include <limits>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  using namespace mien::model;
  Curve curve;
  try
  {
    curve = curveFromJson(JsonReader("fuzz.json"), parseJsonText(fuzz::text(data, size), "fuzz.json"), "");
  }
  catch (const FileFormatError&)
  {
    return 0;
  }
  const std::string saved = toJsonText(nlohmann::ordered_json(toJson(curve)));
  try
  {
    if (!(curveFromJson(JsonReader("saved.json"), parseJsonText(saved, "saved.json"), "") == curve))
    {
      fuzz::propertyFailed("save -> load changed the curve", saved);
    }
  }
  catch (const std::exception& e)
  {
    fuzz::propertyFailed("a loaded curve does not load back after saving", std::string(e.what()) + "\n" + saved);
  }
  // Inside, at and beyond the keys, and far away (extrapolation), through a clip so that the
  // value also becomes a primitive's float.
  Clip clip;
  clip.curves["jaw"] = curve;
  const PrimitiveSet primitives{Rig{}};
  const double start = curve.startTime(), end = curve.endTime();
  for (const double t : {start - 1.0, start, 0.5 * (start + end), end, end + 1.0, 1e300, -1e300,
                         std::numeric_limits<double>::infinity()})
  {
    clip.evaluate(t, primitives, primitives.defaults());
  }
  return 0;
}
