// Rendered frames are written by our own libpng writer: the image reads back as written (rows the
// right way up), and a file that cannot be written is an error naming it, with nothing left.

#include "render/PngWriter.h"
#include "render/PngQueue.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <tuple>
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

std::vector<unsigned char> readBottomUp(const fs::path& file, int& width, int& height)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  width = dims[0];
  height = dims[1];
  const auto* read = static_cast<const unsigned char*>(image->GetScalarPointer());
  return {read, read + static_cast<size_t>(width) * static_cast<size_t>(height) * 3};
}

// One encoder keeps its buffers between images: a smaller image after a larger one, and rows in
// either order, must still come back exactly (a stale tail or a missed flip would show).
TEST(PngWriter, AnEncoderReusedForImagesOfOtherSizesAndRowOrdersWritesEachExactly)
{
  const fs::path dir = fs::temp_directory_path() / ("mien-png-reuse-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PngEncoder encoder;
  for (const auto& [width, height, order] :
       {std::tuple{64, 48, RowOrder::BottomUp}, std::tuple{5, 3, RowOrder::TopDown},
        std::tuple{17, 9, RowOrder::BottomUp}})
  {
    std::vector<unsigned char> pixels(static_cast<size_t>(width * height * 3));
    for (size_t i = 0; i < pixels.size(); ++i)
    {
      pixels[i] = static_cast<unsigned char>((i * 7919) >> 3); // varied, so every filter byte matters
    }
    const fs::path file = dir / ("image-" + std::to_string(width) + ".png");
    encoder.write(file, pixels.data(), width, height, order);
    int readWidth = 0;
    int readHeight = 0;
    std::vector<unsigned char> read = readBottomUp(file, readWidth, readHeight);
    ASSERT_EQ(readWidth, width);
    ASSERT_EQ(readHeight, height);
    if (order == RowOrder::TopDown) // VTK's reader gives rows bottom up
    {
      std::vector<unsigned char> flipped(read.size());
      const size_t row = static_cast<size_t>(width) * 3;
      for (int y = 0; y < height; ++y)
      {
        std::copy_n(read.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(height - 1 - y)), row,
                    flipped.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(y)));
      }
      read = flipped;
    }
    EXPECT_EQ(read, pixels) << width << "x" << height;
  }
  fs::remove_all(dir);
}

// The queue hands back the image written before, to be filled with the next frame; each file
// still holds its own frame, and a failed frame is reported by the next call.
TEST(PngQueue, HandsBackThePreviousImageAndWritesEachFrame)
{
  const fs::path dir = fs::temp_directory_path() / ("mien-png-queue-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  PngQueue queue;
  RgbImage first{4, 2, std::vector<unsigned char>(24, 10), RowOrder::BottomUp};
  RgbImage second{4, 2, std::vector<unsigned char>(24, 200), RowOrder::BottomUp};
  EXPECT_TRUE(queue.write(dir / "0.png", first).pixels.empty());
  const RgbImage back = queue.write(dir / "1.png", second);
  EXPECT_EQ(back.pixels, first.pixels);
  queue.finish();
  int width = 0;
  int height = 0;
  EXPECT_EQ(readBottomUp(dir / "0.png", width, height), first.pixels);
  EXPECT_EQ(readBottomUp(dir / "1.png", width, height), second.pixels);
  queue.write(dir / "no-such-folder" / "2.png", first);
  EXPECT_THROW(queue.finish(), std::runtime_error);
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
