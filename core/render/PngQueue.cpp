#include "render/PngQueue.h"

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

RgbImage PngQueue::collect()
{
  return pending_.valid() ? pending_.get() : RgbImage{}; // get() rethrows the worker's exception
}

RgbImage PngQueue::write(const std::filesystem::path& path, RgbImage image)
{
  RgbImage free = collect();
  pending_ = std::async(std::launch::async, [this, path, image = std::move(image)]() mutable {
    encoder_.write(path, image.pixels.data(), image.width, image.height, image.rows);
    return std::move(image);
  });
  return free;
}

void PngQueue::finish()
{
  collect();
}

} // namespace mien::render
