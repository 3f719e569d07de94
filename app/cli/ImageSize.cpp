#include "cli/ImageSize.h"

#include <sstream>
#include <stdexcept>

namespace mien::cli
{

std::pair<int, int> parseImageSize(const std::string& text)
{
  int w = 0;
  int h = 0;
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || !in.eof() || w < 16 || h < 16 || w > 8192 || h > 8192)
  {
    throw std::runtime_error("--size expects WIDTHxHEIGHT between 16 and 8192, got \"" + text + "\"");
  }
  return {w, h};
}

} // namespace mien::cli
