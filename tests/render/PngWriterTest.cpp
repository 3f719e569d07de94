// Rendered frames are written by our own libpng writer: the image reads back as written (rows the
// right way up), and a file that cannot be written is an error naming it, with nothing left.

#include "PngWriter.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace mien::render
{
namespace
{

namespace fs = std::filesystem;

TEST(PngWriter, WritesTheImageTheRightWayUp)
{
  const fs::path dir = fs::temp_directory_path() / ("mien-png-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "frame.png";
  constexpr int width = 3;
  constexpr int height = 2;
  std::vector<unsigned char> bottomUp(width * height * 3);
  for (size_t i = 0; i < bottomUp.size(); ++i)
  {
    bottomUp[i] = static_cast<unsigned char>(17 * i + 5);
  }
  writeRgbPng(file, bottomUp.data(), width, height);
  vtkNew<vtkPNGReader> reader; // VTK's reader keeps VTK's bottom-up rows: the same bytes back
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], width);
  ASSERT_EQ(dims[1], height);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 3);
  const auto* read = static_cast<const unsigned char*>(image->GetScalarPointer());
  EXPECT_EQ(std::vector<unsigned char>(read, read + bottomUp.size()), bottomUp);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1) << "a temporary file stayed";
  fs::remove_all(dir);
}

TEST(PngWriter, AFileThatCannotBeWrittenIsAnErrorNamingIt)
{
  const fs::path file = fs::temp_directory_path() / "mien-no-such-folder" / "frame.png";
  const unsigned char pixel[3] = {1, 2, 3};
  try
  {
    writeRgbPng(file, pixel, 1, 1);
    FAIL() << "wrote into a folder that does not exist";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": cannot write the image", 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(file.parent_path()));
}

} // namespace
} // namespace mien::render
