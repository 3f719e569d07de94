#include "PngWriter.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace mien::render
{
namespace
{

// The libpng part, with no C++ object alive across its setjmp (libpng reports errors by
// longjmp). Returns false on any error.
bool encode(std::FILE* file, const unsigned char* pixels, bool bottomUp, int width, int height, png_bytep* rows)
{
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png)
  {
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png)))
  {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
  {
    rows[y] = const_cast<png_bytep>(pixels + stride * static_cast<size_t>(bottomUp ? height - 1 - y : y));
  }
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

void write(const std::filesystem::path& path, const unsigned char* pixels, bool bottomUp, int width, int height)
{
  if (width <= 0 || height <= 0 || !pixels)
  {
    throw std::runtime_error(path.string() + ": cannot write an empty image");
  }
  // Beside, then renamed, like writeFileAtomically (AtomicFile.h) but without its flush to disk
  // and read-back: a frame of a batch can be rendered again, and a flush per frame would bind
  // the batch to the disk.
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::filesystem::path temporary = dir / ("." + path.filename().string() + ".writing.png");
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file)
  {
    throw std::runtime_error(path.string() + ": cannot write the image: " +
                             std::error_code(errno, std::generic_category()).message());
  }
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  const bool encoded = encode(file, pixels, bottomUp, width, height, rows.data());
  const bool closed = std::fclose(file) == 0;
  std::error_code ec;
  if (!encoded || !closed)
  {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot write the image");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec)
  {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot write the image: " + ec.message());
  }
}

} // namespace

void writeRgbPng(const std::filesystem::path& path, const unsigned char* bottomUpRows, int width, int height)
{
  write(path, bottomUpRows, true, width, height);
}

void writeTopDownRgbPng(const std::filesystem::path& path, const unsigned char* topDownRows, int width, int height)
{
  write(path, topDownRows, false, width, height);
}

} // namespace mien::render
