#pragma once

#include "render/OffscreenRenderer.h"
#include "render/PngWriter.h"

#include <filesystem>
#include <future>
#include <utility>
#include <vector>

namespace mien::render
{

// Writes a sequence's frames on a worker thread, so that encoding one frame overlaps rendering
// the next. One frame in flight at a time: write() first waits for the one before and reports
// its error, so a failed frame stops the sequence at the next frame.
//
// The images go round: write() takes the frame to write and hands back the one written before
// it, for the caller to read the next frame into, and the encoder keeps its buffers; so a
// sequence allocates nothing per frame (fresh pages cost as much as encoding on this VM).
class PngQueue
{
public:
  PngQueue() = default;
  PngQueue(const PngQueue&) = delete;
  PngQueue& operator=(const PngQueue&) = delete;
  ~PngQueue(); // waits for the frame in flight; its error is lost, so call finish()

  // Returns an image whose pixels are free to overwrite (empty at first).
  RgbImage write(const std::filesystem::path& path, RgbImage image);
  // Waits for the frame in flight; throws its error (std::runtime_error naming the file).
  void finish();
  // The files written since the last call, in order: every one but the frame in flight (all of
  // them after finish()).
  std::vector<WrittenPng> takeWritten();

private:
  RgbImage collect();

  PngEncoder encoder_; // used by the one worker in flight
  std::future<std::pair<RgbImage, WrittenPng>> pending_;
  std::vector<WrittenPng> written_;
};

} // namespace mien::render
