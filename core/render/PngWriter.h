#pragma once

#include <filesystem>

namespace mien::render
{

// Writes an 8-bit RGB image, rows bottom up (as VTK holds them), to `path` as PNG, atomically
// (a temporary file beside it, then a rename). Throws std::runtime_error naming the file.
//
// Through libpng directly rather than vtkPNGWriter: a batch of frames is bound by the encoding,
// and VTK's writer leaves libpng to try all five row filters on every row. One filter (Sub, which
// suits the gradient background and the smooth shading) with zlib level 1 and run-length
// matching encodes several times faster, in files of about the same size.
void writeRgbPng(const std::filesystem::path& path, const unsigned char* bottomUpRows, int width, int height);

// The same for rows top down (RgbImage's order).
void writeTopDownRgbPng(const std::filesystem::path& path, const unsigned char* topDownRows, int width, int height);

} // namespace mien::render
