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

// Under the sanitizer preset, LeakSanitizer's exit-time tracer itself crashes now and then beside
// Mesa's and the runtime's threads ("Tracer caught signal 11", then "LeakSanitizer has encountered
// a fatal error"): a failure of the tool, not a finding (docs/reliability.md). A leak it finds is
// reported otherwise ("detected memory leaks") and is never run again.
inline bool leakTracerCrashed(const RunResult& result)
{
  return result.output.find("Tracer caught signal") != std::string::npos &&
         result.output.find("LeakSanitizer has encountered a fatal error") != std::string::npos;
}

#ifdef MIEN_EXECUTABLE
// `mien ARGUMENTS` as a user types it (the test target defines MIEN_EXECUTABLE), with
// `environment` ("NAME=VALUE ...") before it when given. Where the leak check's tracer crashed,
// the command runs once more with the leak check off (AddressSanitizer still checks every
// access), and the test's log says so. Every command the tests run may run twice: a rerun of a
// `mien` command over its own output is what a user does after a crash too.
inline RunResult runMien(const std::string& arguments, const std::string& environment = "")
{
  const std::string command = std::string(MIEN_EXECUTABLE) + " " + arguments;
  const std::string prefix = environment.empty() ? "" : environment + " ";
  RunResult result = runCommand(prefix + command);
  if (leakTracerCrashed(result))
  {
    std::fprintf(stderr, "LeakSanitizer's tracer crashed (not a finding); running again without the leak check: %s\n",
                 arguments.c_str());
    result = runCommand(prefix + "ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" " + command);
  }
  return result;
}
#endif

} // namespace mien::testing
