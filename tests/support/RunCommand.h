#pragma once
// Runs a shell command line as a user would and collects what it prints (stdout and stderr
// together) and its exit code: the command-line tests' way of running `mien` (runMien).

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace mien::testing
{

struct RunResult
{
  int exitCode;
  std::string output; // stdout and stderr together
};

inline RunResult runCommand(const std::string& commandLine)
{
  FILE* pipe = ::popen((commandLine + " 2>&1").c_str(), "r");
  std::string output;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
  {
    output.append(buffer.data(), n);
  }
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

#ifdef MIEN_EXECUTABLE
// `mien ARGUMENTS` as a user types it (the test target defines MIEN_EXECUTABLE), with
// `environment` ("NAME=VALUE ...") before it when given.
inline RunResult runMien(const std::string& arguments, const std::string& environment = "")
{
  return runCommand((environment.empty() ? "" : environment + " ") + std::string(MIEN_EXECUTABLE) + " " + arguments);
}
#endif

} // namespace mien::testing
