#pragma once
// --size WIDTHxHEIGHT, as `render` and `dataset` take it.

#include <string>
#include <utility>

namespace mien::cli
{

// Width and height, each in 16..8192; throws std::runtime_error naming the option otherwise.
std::pair<int, int> parseImageSize(const std::string& text);

} // namespace mien::cli
