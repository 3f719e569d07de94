#pragma once
// Line-by-line tokens of a text file, for the readers of text formats (OBJ and MTL here, OFF,
// ASCII STL and PLY in plugins/meshes): lines counted from the first, tokens split at blanks,
// numbers parsed exactly (std::from_chars, the whole token or nothing), and every error a
// FileFormatError prefixed with the file name and line number ("face.obj:12: ...").

#include "model/base/FileFormatError.h"

#include <charconv>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

namespace mien::model
{

// The whole token as a number of type T: std::from_chars (no blanks, nothing after the number)
// after one optional leading '+', which strtod and every exporter's reader accept ("v +1 -1 +1");
// false when it is not a number or is beyond T's range. Exponents, "1." and ".5" are numbers;
// "nan" and "inf" parse, and the callers that need finite values refuse them.
template <typename T>
bool parseWhole(std::string_view token, T& value)
{
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+')
  {
    token.remove_prefix(1);
  }
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return !token.empty() && ec == std::errc() && ptr == token.data() + token.size();
}

// A number read as a double, finite and at most 1e30 in magnitude (as a project keeps it), then
// rounded once to float; false otherwise (OBJ's coordinates, texture coordinates and colours).
bool parseCoordinate(std::string_view token, float& value);

class TextScanner
{
public:
  // What separates tokens: every ASCII blank but the line break (OBJ takes " \t\r" only).
  static constexpr std::string_view allBlanks = " \t\r\f\v";

  // `text` must outlive the scanner; `firstLine` is the number of its first line (a body after
  // a header scanned on its own).
  TextScanner(std::string_view text, std::string name, std::size_t firstLine = 1, std::string_view blanks = allBlanks)
    : text_(text)
    , name_(std::move(name))
    , blanks_(blanks)
    , line_(firstLine - 1)
  {
  }

  // The next line holding something other than blanks (and, when `comments`, other than a `#`
  // comment, which is then cut off); false at the end of the text.
  bool nextLine(bool comments = true)
  {
    while (pos_ < text_.size())
    {
      ++line_;
      std::size_t end = text_.find('\n', pos_);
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
      if (rest_.find_first_not_of(blanks_) != std::string_view::npos)
      {
        return true;
      }
    }
    rest_ = {};
    return false;
  }

  // The next token of the line; empty at its end.
  std::string_view token()
  {
    const std::size_t begin = rest_.find_first_not_of(blanks_);
    if (begin == std::string_view::npos)
    {
      rest_ = {};
      return {};
    }
    rest_.remove_prefix(begin);
    const std::size_t end = rest_.find_first_of(blanks_);
    const std::string_view t = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end);
    last_ = t;
    return t;
  }
  // What is left of the line, without the blanks around it; the line is then used up.
  std::string_view restOfLine();
  // The token token() (or a number reader) returned last.
  std::string_view lastToken() const { return last_; }
  bool atLineEnd() const { return rest_.find_first_not_of(blanks_) == std::string_view::npos; }

  // The next token as a finite float (std::from_chars to float: rounded once, as OpenMesh reads
  // the same text); fails naming `what` otherwise.
  float finiteFloat(const std::string& what);
  // A coordinate: finiteFloat, and at most 1e30 in magnitude, as a project keeps it (found by
  // fuzzing, fuzz/stl.cpp: an ASCII STL vertex at 1.7e34 was imported and the face then saved as
  // a project that did not load).
  float coordinate(const std::string& what);
  // The next token as an integer in [min, max].
  long long integer(const std::string& what, long long min, long long max);

  // Throws FileFormatError "<name>:<line>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

  std::size_t line() const { return line_; }
  const std::string& name() const { return name_; }

private:
  std::string_view text_;
  std::string name_;
  std::string_view blanks_;
  std::size_t pos_ = 0;
  std::size_t line_;
  std::string_view rest_;
  std::string_view last_;
};

} // namespace mien::model
