// The vocabulary layer reader (parseVocabulary), as the program reads a layer: against the
// default face's primitives, with the built-in FACS layer as the one it may build on. A layer
// that loads must evaluate within its ranges, and its readout and solve must give finite unit
// values in [0, 1] for what it evaluates to.

#include "FuzzSupport.h"
#include "model/generator/DefaultFace.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace mien;
  using namespace mien::model;
  static const PrimitiveSet primitives = defaultDocument({.triangles = 2000}).buildPrimitives();
  static const Vocabularies builtIn = builtInVocabularies(primitives);
  Vocabulary layer;
  try
  {
    layer = parseVocabulary(fuzz::text(data, size), "fuzz.json", primitives, builtIn.find("facs"));
  }
  catch (const FileFormatError& e)
  {
    fuzz::outcome("refused", e.what());
    return 0;
  }
  // Every unit at full intensity at once, then what it reads back as.
  const std::vector<float> full(static_cast<std::size_t>(layer.size()), 1.0f);
  const PrimitiveValues pose = layer.evaluate(full, primitives.defaults());
  for (int p = 0; p < primitives.size(); ++p)
  {
    const float v = pose[static_cast<std::size_t>(p)];
    if (!std::isfinite(v) || v < std::min(layer.low(p), primitives[p].defaultValue) ||
        v > std::max(layer.high(p), primitives[p].defaultValue))
    {
      fuzz::propertyFailed("a layer evaluates beyond its ranges", primitives[p].name + " " + std::to_string(v));
    }
  }
  for (const UnitActivation& a : layer.readout(pose))
  {
    if (!std::isfinite(a.value) || a.unit < 0 || a.unit >= layer.size())
    {
      fuzz::propertyFailed("a readout that is not a finite value of one of the layer's units", layer.describe({a}));
    }
  }
  for (const float v : layer.solve(pose))
  {
    if (!(v >= 0.0f && v <= 1.0f))
    {
      fuzz::propertyFailed("a solved unit value outside [0, 1]", std::to_string(v));
    }
  }
  fuzz::outcome("accepted", layer.name() + ": " + std::to_string(layer.size()) + " units, reads back as " +
                              layer.describe(layer.readout(pose)));
  return 0;
}
