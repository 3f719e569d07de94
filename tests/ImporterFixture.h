#pragma once
// What the importer tests share: a private folder per test (removed after it), the built-in
// plugins, writing a file there and importing one the way the program does (by score).

#include "builtins/Builtins.h"
#include "model/base/FileFormatError.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mien::plugin
{

class ImporterTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() / ("mien-import-test-" + std::to_string(::getpid()) + "-" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    registerBuiltins(registry_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path write(const std::string& name, const std::string& bytes)
  {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
  ImportResult import(const std::filesystem::path& path) { return readWith(registry_.importerFor(path), path); }
  // The message of the FileFormatError that reading `path` (with `importer`, or the best) throws.
  std::string errorOf(const std::filesystem::path& path, const std::string& importer = "")
  {
    try
    {
      readWith(registry_.importerFor(path, importer), path);
    }
    catch (const model::FileFormatError& e)
    {
      return e.what();
    }
    catch (const std::exception& e)
    {
      return std::string("not a FileFormatError: ") + e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
  Registry registry_;
};

} // namespace mien::plugin
