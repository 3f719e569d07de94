// Waters' muscle.dat and expression-macros.dat, the geometry fixed (WatersFuzz.h). The input is
// muscle.dat, then, after a line "%%", expression-macros.dat (no such line: no macros file).

#include "WatersFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mien::waters::WatersTexts texts = mien::fuzz::smallWatersSet();
  const std::string input = mien::fuzz::text(data, size);
  const size_t split = input.find("\n%%\n");
  texts.muscle = input.substr(0, split);
  if (split != std::string::npos)
  {
    texts.macros = input.substr(split + 4);
  }
  mien::fuzz::readWatersAndCheck(texts);
  return 0;
}
