#pragma once

#include "OffscreenRenderer.h"

#include <filesystem>
#include <future>

namespace mien::render
{

// Writes a sequence's frames on a worker thread, so that encoding one frame overlaps rendering
// the next (the encoding costs about half a render at 800x800). One frame in flight at a time:
// write() first waits for the one before and reports its error, so a failed frame stops the
// sequence at the next frame.
class PngQueue
{
public:
  PngQueue() = default;
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;
  ~PngQueue(); // waits for the frame in flight; its error is lost, so call finish()

  void write(const std::filesystem::path& path, RgbImage image);
  // Waits for the frame in flight; throws its error (std::runtime_error naming the file).
  void finish();

private:
  std::future<void> pending_;
};

} // namespace mien::render
