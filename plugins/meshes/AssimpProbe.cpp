#include "meshes/AssimpProbe.h"

#include "model/base/FileFormatError.h"

#include <assimp/Importer.hpp>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mien::meshes
{
namespace
{

// How the child ends when Assimp returns: exit codes no crash handler uses (ASan exits with 1).
constexpr int readIt = 0;
constexpr int refusedIt = 86;

} // namespace

void probeAssimpInChild(const std::string& path, const std::string& name, unsigned flags)
{
  const pid_t child = ::fork();
  if (child < 0)
  {
    throw std::runtime_error(name + ": cannot start the process that checks the file (" + std::strerror(errno) + ")");
  }
  if (child == 0)
  {
    // Only Assimp runs here, then the child ends without running this program's atexit
    // handlers or destructors (which belong to the parent). No core file for a crash we expect.
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);
    Assimp::Importer importer;
    const bool read = importer.ReadFile(path, flags) != nullptr;
    ::_exit(read ? readIt : refusedIt);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
  {
    if (errno != EINTR)
    {
      throw std::runtime_error(name + ": cannot wait for the process that checks the file (" + std::strerror(errno) +
                               ")");
    }
  }
  // Killed by a signal, or (under a sanitizer, which catches the signal, reports and exits) any
  // other ending than the two the child gives.
  const bool lived = WIFEXITED(status) && (WEXITSTATUS(status) == readIt || WEXITSTATUS(status) == refusedIt);
  if (!lived)
  {
    const std::string how = WIFSIGNALED(status) ? std::string(::strsignal(WTERMSIG(status)))
                                                : "exit status " + std::to_string(WEXITSTATUS(status));
    throw model::FileFormatError(name +
                                 ": Assimp (Debian's 5.2.5, which reads this format) crashed reading the file (" + how +
                                 "): it is malformed in a way Assimp does not check, and is refused");
  }
}

} // namespace mien::meshes
