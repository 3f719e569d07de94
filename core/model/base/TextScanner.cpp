#include "model/base/TextScanner.h"

#include <cmath>

namespace mien::model
{

bool parseCoordinate(std::string_view token, float& value)
{
  double d = 0;
  if (!parseWhole(token, d) || !std::isfinite(d) || std::fabs(d) > 1e30)
  {
    return false;
  }
  value = static_cast<float>(d);
  return true;
}

std::string_view TextScanner::restOfLine()
{
  std::string_view rest = rest_;
  rest_ = {};
  const std::size_t begin = rest.find_first_not_of(blanks_);
  if (begin == std::string_view::npos)
  {
    return {};
  }
  rest.remove_prefix(begin);
  return rest.substr(0, rest.find_last_not_of(blanks_) + 1);
}

float TextScanner::finiteFloat(const std::string& what)
{
  const std::string_view t = token();
  float value = 0;
  if (!parseWhole(t, value))
  {
    fail("expected a number for " + what + ", got \"" + std::string(t) + "\"");
  }
  if (!std::isfinite(value))
  {
    fail(what + " is not a finite number (\"" + std::string(t) + "\")");
  }
  return value;
}

float TextScanner::coordinate(const std::string& what)
{
  const float value = finiteFloat(what);
  if (std::fabs(value) > 1e30f)
  {
    fail(what + " is beyond 1e30 in magnitude (\"" + std::string(last_) + "\")");
  }
  return value;
}

long long TextScanner::integer(const std::string& what, long long min, long long max)
{
  const std::string_view t = token();
  long long value = 0;
  if (!parseWhole(t, value))
  {
    fail("expected an integer for " + what + ", got \"" + std::string(t) + "\"");
  }
  if (value < min || value > max)
  {
    fail(what + " " + std::to_string(value) + " out of range (" + std::to_string(min) + ".." + std::to_string(max) +
         ")");
  }
  return value;
}

void TextScanner::fail(const std::string& message) const
{
  throw FileFormatError(name_ + ":" + std::to_string(line_) + ": " + message);
}

} // namespace mien::model
