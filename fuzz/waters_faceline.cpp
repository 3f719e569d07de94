// Waters' faceline.dat, the other files fixed (WatersFuzz.h). The fixed index.dat uses
// nodes 1-3 only (one triangle), so any faceline of 3 nodes or more gets through.

#include "WatersFuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  mien::waters::WatersTexts texts = mien::fuzz::smallWatersSet();
  texts.faceline = mien::fuzz::text(data, size);
  texts.index = "1\n1000 1 2 3\n";
  mien::fuzz::readWatersAndCheck(texts);
  return 0;
}
