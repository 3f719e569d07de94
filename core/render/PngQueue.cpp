#include "PngQueue.h"

#include "PngWriter.h"

#include <utility>

namespace mien::render
{

PngQueue::~PngQueue()
{
  if (pending_.valid())
  {
    pending_.wait();
  }
}

void PngQueue::write(const std::filesystem::path& path, RgbImage image)
{
  finish();
  pending_ = std::async(std::launch::async, [path, image = std::move(image)] {
    writeTopDownRgbPng(path, image.pixels.data(), image.width, image.height);
  });
}

void PngQueue::finish()
{
  if (pending_.valid())
  {
    pending_.get(); // rethrows the worker's exception
  }
}

} // namespace mien::render
