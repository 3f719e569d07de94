#pragma once
// Line-by-line tokens of a text mesh file, for the validators: numbers parsed exactly
// (std::from_chars) and every error prefixed with the file name and line number.

#include "model/base/FileFormatError.h"

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace mien::meshes
{

class TextScanner
{
public:
  TextScanner(std::string_view text, std::string name, size_t firstLine = 1)
    : text_(text)
    , name_(std::move(name))
    , line_(firstLine - 1)
  {
  }

  // The next line holding something other than whitespace and `#` comments (when `comments`);
  // false at the end of the text.
  bool nextLine(bool comments = true)
  {
    while (pos_ < text_.size())
    {
      ++line_;
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos)
      {
        end = text_.size();
      }
      rest_ = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      if (comments)
      {
        rest_ = rest_.substr(0, rest_.find('#'));
      }
      if (rest_.find_first_not_of(" \t\r\f\v") != std::string_view::npos)
      {
        return true;
      }
    }
    rest_ = {};
    return false;
  }

  std::string_view token()
  {
    const size_t begin = rest_.find_first_not_of(" \t\r\f\v");
    if (begin == std::string_view::npos)
    {
      rest_ = {};
      return {};
    }
    rest_.remove_prefix(begin);
    const size_t end = rest_.find_first_of(" \t\r\f\v");
    const std::string_view t = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end);
    last_ = t;
    return t;
  }
  // What is left of the line, without the whitespace around it; the line is then used up.
  std::string_view restOfLine()
  {
    std::string_view rest = rest_;
    rest_ = {};
    const size_t begin = rest.find_first_not_of(" \t\r\f\v");
    if (begin == std::string_view::npos)
    {
      return {};
    }
    rest.remove_prefix(begin);
    return rest.substr(0, rest.find_last_not_of(" \t\r\f\v") + 1);
  }
  // The token token() (or a number reader) returned last.
  std::string_view lastToken() const { return last_; }
  bool atLineEnd() const { return rest_.find_first_not_of(" \t\r\f\v") == std::string_view::npos; }

  float finiteFloat(const std::string& what)
  {
    const std::string_view t = token();
    float value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
    {
      fail("expected a number for " + what + ", got \"" + std::string(t) + "\"");
    }
    if (!std::isfinite(value))
    {
      fail(what + " is not a finite number (\"" + std::string(t) + "\")");
    }
    return value;
  }

  // A coordinate: finite, and at most 1e30 in magnitude, as a project keeps it (found by fuzzing,
  // fuzz/stl.cpp: an ASCII STL vertex at 1.7e34 was imported and the face then saved as a
  // project that did not load).
  float coordinate(const std::string& what)
  {
    const float value = finiteFloat(what);
    if (std::fabs(value) > 1e30f)
    {
      fail(what + " is beyond 1e30 in magnitude (\"" + std::string(last_) + "\")");
    }
    return value;
  }

  long long integer(const std::string& what, long long min, long long max)
  {
    const std::string_view t = token();
    long long value = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
    {
      fail("expected an integer for " + what + ", got \"" + std::string(t) + "\"");
    }
    if (value < min || value > max)
    {
      fail(what + " " + std::to_string(value) + " out of range (" + std::to_string(min) + ".." +
           std::to_string(max) + ")");
    }
    return value;
  }

  [[noreturn]] void fail(const std::string& message) const
  {
    throw model::FileFormatError(name_ + ":" + std::to_string(line_) + ": " + message);
  }

  size_t line() const { return line_; }
  const std::string& name() const { return name_; }

private:
  std::string_view text_;
  std::string name_;
  size_t pos_ = 0;
  size_t line_;
  std::string_view rest_;
  std::string_view last_;
};

// Appends polygon `poly` after checking its size and that it repeats no vertex; `fail` throws.
template <typename Fail>
void addPolygon(std::vector<int>& offsets, std::vector<int>& indices, const std::vector<int>& poly, Fail&& fail)
{
  if (poly.size() < 3)
  {
    fail("a face needs at least 3 vertices, got " + std::to_string(poly.size()));
  }
  for (size_t i = 0; i < poly.size(); ++i)
  {
    for (size_t j = i + 1; j < poly.size(); ++j)
    {
      if (poly[i] == poly[j])
      {
        fail("face repeats vertex " + std::to_string(poly[i]));
      }
    }
  }
  if (offsets.empty())
  {
    offsets.push_back(0);
  }
  indices.insert(indices.end(), poly.begin(), poly.end());
  offsets.push_back(static_cast<int>(indices.size()));
}

} // namespace mien::meshes
