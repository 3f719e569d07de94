// The take readers (plugins/clips), one target per importer: fuzz/CMakeLists.txt builds this
// file once for each, naming the importer's factory (MIEN_TAKE_IMPORTER) and the extension its
// input is written with (MIEN_TAKE_EXTENSION). Each input is read as the program reads a take
// (readTakeWith, the options at their defaults): it is refused with an error naming the file, or
// it is a whole take that maps through the built-in layers onto a clip (TakeFuzz.h).

#include "TakeFuzz.h"
#include "clips/ClipImporters.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const auto importer = mien::plugin::MIEN_TAKE_IMPORTER();
  mien::fuzz::readTakeAndCheck(*importer, data, size, MIEN_TAKE_EXTENSION);
  return 0;
}
