#include "render/PngWriter.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace mien::render
{
namespace
{

constexpr int compressionLevel = 2; // libdeflate's 2 is faster than its 1 on rendered frames, and smaller

void putBigEndian(std::vector<unsigned char>& out, std::uint32_t value)
{
  out.push_back(static_cast<unsigned char>(value >> 24));
  out.push_back(static_cast<unsigned char>(value >> 16));
  out.push_back(static_cast<unsigned char>(value >> 8));
  out.push_back(static_cast<unsigned char>(value));
}

// Appends one PNG chunk: length, type, data, CRC-32 of type and data.
void putChunk(std::vector<unsigned char>& out, const char (&type)[5], const unsigned char* data, size_t size)
{
  putBigEndian(out, static_cast<std::uint32_t>(size));
  const size_t typeAt = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + size);
  putBigEndian(out, libdeflate_crc32(0, out.data() + typeAt, size + 4));
}

// Each row as PNG's Sub filter has it: a filter byte (1), then each byte less the one three
// before it (the same channel of the pixel to the left). Written plainly so the compiler
// vectorises it.
void filterRows(const unsigned char* rgb, int width, int height, RowOrder order, unsigned char* out)
{
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
  {
    const unsigned char* __restrict in =
      rgb + stride * static_cast<size_t>(order == RowOrder::BottomUp ? height - 1 - y : y);
    unsigned char* __restrict row = out + (stride + 1) * static_cast<size_t>(y);
    row[0] = 1;
    for (size_t x = 0; x < 3; ++x)
    {
      row[1 + x] = in[x];
    }
    for (size_t x = 3; x < stride; ++x)
    {
      row[1 + x] = static_cast<unsigned char>(in[x] - in[x - 3]);
    }
  }
}

} // namespace

struct PngEncoder::Impl
{
  libdeflate_compressor* compressor = libdeflate_alloc_compressor(compressionLevel);
  std::vector<unsigned char> filtered;
  std::vector<unsigned char> compressed;
  std::vector<unsigned char> file;

  ~Impl() { libdeflate_free_compressor(compressor); }
};

PngEncoder::PngEncoder()
  : impl_(std::make_unique<Impl>())
{
  if (!impl_->compressor)
  {
    throw std::bad_alloc();
  }
}

PngEncoder::~PngEncoder() = default;

WrittenPng PngEncoder::write(const std::filesystem::path& path, const unsigned char* rgb, int width, int height,
                             RowOrder rows)
{
  if (width <= 0 || height <= 0 || !rgb)
  {
    throw std::runtime_error(path.string() + ": cannot write an empty image");
  }
  Impl& d = *impl_;
  d.filtered.resize((static_cast<size_t>(width) * 3 + 1) * static_cast<size_t>(height));
  filterRows(rgb, width, height, rows, d.filtered.data());
  d.compressed.resize(libdeflate_zlib_compress_bound(d.compressor, d.filtered.size()));
  const size_t compressedSize = libdeflate_zlib_compress(d.compressor, d.filtered.data(), d.filtered.size(),
                                                         d.compressed.data(), d.compressed.size());
  if (compressedSize == 0)
  {
    throw std::runtime_error(path.string() + ": cannot write the image: the compressor ran out of room");
  }

  static constexpr std::array<unsigned char, 8> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  d.file.assign(signature.begin(), signature.end());
  std::vector<unsigned char> header;
  putBigEndian(header, static_cast<std::uint32_t>(width));
  putBigEndian(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 2, 0, 0, 0}); // 8 bits, RGB, deflate, adaptive filtering, no interlace
  putChunk(d.file, "IHDR", header.data(), header.size());
  constexpr size_t maxChunk = size_t{1} << 30; // a chunk holds at most 2^31 - 1 bytes
  for (size_t at = 0; at < compressedSize; at += maxChunk)
  {
    putChunk(d.file, "IDAT", d.compressed.data() + at, std::min(maxChunk, compressedSize - at));
  }
  putChunk(d.file, "IEND", nullptr, 0);

  // Beside, then renamed, like writeFileAtomically (AtomicFile.h) but without its flush to disk
  // and read-back: a frame of a batch can be rendered again, and a flush per frame would bind
  // the batch to the disk.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::filesystem::path temporary = dir / ("." + path.filename().string() + ".writing.png");
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (!out)
  {
    throw std::runtime_error(path.string() +
                             ": cannot write the image: " + std::error_code(errno, std::generic_category()).message());
  }
  const bool written = std::fwrite(d.file.data(), 1, d.file.size(), out) == d.file.size();
  const int writeError = errno;
  const bool closed = std::fclose(out) == 0;
  std::error_code ec;
  if (!written || !closed)
  {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot write the image: " +
                             std::error_code(written ? errno : writeError, std::generic_category()).message());
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec)
  {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot write the image: " + ec.message());
  }
  return {path, d.file.size(), pngCrc32(d.file.data(), d.file.size())};
}

std::uint32_t pngCrc32(const void* bytes, std::size_t size)
{
  return libdeflate_crc32(0, bytes, size);
}

void writeRgbPng(const std::filesystem::path& path, const unsigned char* bottomUpRows, int width, int height)
{
  PngEncoder().write(path, bottomUpRows, width, height, RowOrder::BottomUp);
}

} // namespace mien::render
