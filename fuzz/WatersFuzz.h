#pragma once
// The three Waters targets share this: read a data set from memory, and check that what is read
// saves as a project that loads back to the same document.

#include "FuzzSupport.h"
#include "model/formats/ProjectFile.h"
#include "waters/WatersFace.h"

namespace mien::fuzz
{

// A small valid data set (the shape of BadWatersData in tests/WatersFaceTest.cpp): each target
// replaces one file with the fuzzer's input. Six half-face nodes, two on the midline.
inline waters::WatersTexts smallWatersSet()
{
  waters::WatersTexts texts;
  texts.faceline = "6\n0 0 1\n-1 0 1\n-1 1 1\n0 1 1\n-2 0 0.5\n-2 1 0.5\n";
  texts.index = "2\n1 2 3 4\n1000 2 5 6\n";
  texts.muscle = "2\nLeft_Test\n-1 0 1\n-1 1 0\n0.1 2 40 1\nCentre\n0 0 1\n0 1 0\n0.5 3 30 1\n";
  return texts;
}

inline void readWatersAndCheck(const waters::WatersTexts& texts)
{
  std::vector<std::string> warnings;
  model::Document doc;
  try
  {
    doc = waters::parseWatersFace(texts, "fuzz", warnings);
  }
  catch (const model::FileFormatError&)
  {
    return;
  }
  const std::string saved = model::projectToText(doc);
  try
  {
    if (!(model::parseProject(saved, "saved.mien", ".").document == doc))
    {
      propertyFailed("Waters' data saved as a project loads back different", saved);
    }
  }
  catch (const model::FileFormatError& e)
  {
    propertyFailed("Waters' data saved as a project does not load", e.what());
  }
}

} // namespace mien::fuzz
