#pragma once
// Small text helpers for reading names people give things (parts, materials, primitives), where
// case does not matter.

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>
#include <string_view>

namespace mien::model
{

// ASCII lower case (names in files are ASCII; other bytes pass through).
inline std::string toLower(std::string_view s)
{
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// Whether `s` contains one of `words` (as given: lower-case `s` first to ignore case).
inline bool containsAny(std::string_view s, std::initializer_list<std::string_view> words)
{
  return std::any_of(words.begin(), words.end(), [&](std::string_view w) { return s.find(w) != s.npos; });
}

} // namespace mien::model
