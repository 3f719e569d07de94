// Linked into the programs that render, in sanitizer builds only (app/ and tests/CMakeLists.txt).
// Mesa's software driver leaks a few small blocks and is unloaded at exit before LeakSanitizer
// looks, so the leaks show as "<unknown module>" and no suppression can name them. Opened once
// more with RTLD_NODELETE it stays mapped; lsan.supp then suppresses it by name, and leak
// checking stays on for everything else (docs/PLATFORM.md's recipe).

#include <dlfcn.h>

namespace
{
[[maybe_unused]] const bool mesaKept = [] {
  ::dlopen("/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", RTLD_NOW | RTLD_NODELETE);
  return true;
}();
} // namespace
