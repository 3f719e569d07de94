// Waters' index.dat, the other files fixed (WatersFuzz.h).

#include "WatersFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mien::waters::WatersTexts texts = mien::fuzz::smallWatersSet();
  texts.index = mien::fuzz::text(data, size);
  mien::fuzz::readWatersAndCheck(texts);
  return 0;
}
