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
  if (!pending_.valid())
  {
    return {};
  }
  auto [image, written] = pending_.get(); // rethrows the worker's exception
  written_.push_back(std::move(written));
  return std::move(image);
}

RgbImage PngQueue::write(const std::filesystem::path& path, RgbImage image)
{
  RgbImage free = collect();
  pending_ = std::async(std::launch::async, [this, path, image = std::move(image)]() mutable {
    WrittenPng written = encoder_.write(path, image.pixels.data(), image.width, image.height, image.rows);
    return std::pair(std::move(image), std::move(written));
  });
  return free;
}

void PngQueue::finish()
{
  collect();
}

std::vector<WrittenPng> PngQueue::takeWritten()
{
  std::vector<WrittenPng> taken;
  taken.swap(written_);
  return taken;
}

} // namespace mien::render
