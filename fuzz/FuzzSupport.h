#pragma once
// What the fuzz targets share. A reader may refuse an input only with its own error type
// (FileFormatError, CurveError); any other exception escapes and libFuzzer reports it as a
// crash. What a reader accepts must also survive saving and loading back: a broken property
// aborts with a message, so libFuzzer keeps the input that broke it.
//
// Readers that take a path (the importer plugins) get the input as a file: InputFile writes it
// under a fixed name in a private folder of the process. MIEN_FUZZ_VERBOSE=1 prints what became
// of each input (to check seeds: `MIEN_FUZZ_VERBOSE=1 build-fuzz/fuzz/mien_fuzz_ply FILE...`).

#include "model/base/FileFormatError.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace mien::fuzz
{

[[noreturn]] inline void propertyFailed(const std::string& what, const std::string& detail)
{
  std::fprintf(stderr, "\nfuzz property failed: %s\n%s\n", what.c_str(), detail.c_str());
  std::fflush(stderr);
  std::abort();
}

inline std::string text(const std::uint8_t* data, std::size_t size)
{
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline bool verbose()
{
  static const bool on = std::getenv("MIEN_FUZZ_VERBOSE") != nullptr;
  return on;
}

// Prints (when verbose) what became of the input: "refused: <message>" or "accepted: <what>".
inline void outcome(const char* kind, const std::string& detail)
{
  if (verbose())
  {
    std::fprintf(stderr, "%s: %s\n", kind, detail.c_str());
  }
}

// A folder of this process's own (mkdtemp), removed with everything in it at exit.
inline const std::filesystem::path& privateFolder()
{
  struct Folder
  {
    std::filesystem::path path;
    Folder()
    {
      std::string pattern = (std::filesystem::temp_directory_path() / "mien-fuzz-XXXXXX").string();
      if (::mkdtemp(pattern.data()) == nullptr)
      {
        propertyFailed("cannot make a temporary folder", pattern);
      }
      path = pattern;
    }
    ~Folder()
    {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

// The input written to privateFolder()/input<extension> (the same name for every input of the
// process), removed again when the run is done, so the folder holds nothing but the current
// input (a file the input refers to, a texture or buffer, is never found there but itself).
class InputFile
{
public:
  InputFile(const std::uint8_t* data, std::size_t size, const std::string& extension)
    : path_(privateFolder() / ("input" + extension))
  {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out.flush())
    {
      propertyFailed("cannot write the input file", path_.string());
    }
  }
  ~InputFile()
  {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

// A refusal is a normal outcome, but (Plugin.h) its message must name the file: one that does
// not is an error that escaped from somewhere the reader did not expect (std::invalid_argument
// from a mesh it built, std::bad_alloc, a library's own exception).
inline void refusalNamesTheFile(const std::exception& e, const std::filesystem::path& file)
{
  const std::string message = e.what();
  if (message.rfind(file.string() + ":", 0) != 0)
  {
    propertyFailed("a refusal does not name the file", message);
  }
  outcome("refused", message);
}

} // namespace mien::fuzz
