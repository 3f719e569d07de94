#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>

namespace mien::render
{

// Which way an image's rows run in memory: VTK (and OpenGL) hold them bottom up.
enum class RowOrder
{
  TopDown,
  BottomUp,
};

// A PNG written: where, how many bytes, and the CRC-32 of the whole file (zlib's polynomial, as
// `crc32` and Python's zlib.crc32 compute it), for the manifests that say which files are whole.
struct WrittenPng
{
  std::filesystem::path path;
  std::uintmax_t bytes = 0;
  std::uint32_t crc32 = 0;
};

// The CRC-32 of `size` bytes (libdeflate's, the same polynomial as zlib's).
std::uint32_t pngCrc32(const void* bytes, std::size_t size);

// Encodes 8-bit RGB images as PNG and writes them atomically (a temporary file beside, then a
// rename). Throws std::runtime_error naming the file.
//
// Our own encoder rather than vtkPNGWriter or libpng: a batch of frames is bound by the encoding,
// VTK's writer leaves libpng to try all five row filters on every row, and both allocate their
// compression state and buffers for every image (on this VM the fresh pages cost as much as the
// compression). One filter (Sub, which suits the gradient background and the smooth shading)
// and libdeflate's level 2, with the compressor and buffers kept from one image to the next,
// encode an 800x800 frame in about 5 ms, in a file a fifth smaller than zlib's level 1 gives.
//
// One encoder is for one thread at a time.
class PngEncoder
{
public:
  PngEncoder();
  ~PngEncoder();
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  WrittenPng write(const std::filesystem::path& path, const unsigned char* rgb, int width, int height, RowOrder rows);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One image, rows bottom up (as VTK holds them), through a fresh encoder.
void writeRgbPng(const std::filesystem::path& path, const unsigned char* bottomUpRows, int width, int height);

} // namespace mien::render
