#include "model/base/Version.h"

namespace mien
{

const char* version()
{
  return MIEN_VERSION;
}

} // namespace mien
