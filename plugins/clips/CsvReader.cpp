#include "clips/CsvReader.h"

#include "model/base/FileFormatError.h"
#include "model/base/JsonText.h"
#include "model/base/TextScanner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace mien::plugin
{

namespace
{
std::string_view trimmed(std::string_view s)
{
  constexpr std::string_view blanks = " \t\r\f\v";
  const std::size_t begin = s.find_first_not_of(blanks);
  if (begin == std::string_view::npos)
  {
    return {};
  }
  return s.substr(begin, s.find_last_not_of(blanks) - begin + 1);
}

// A cell quoted in a message: short, and printable whatever the file held.
std::string quoted(std::string_view cell)
{
  std::string text(cell.substr(0, 40));
  if (!model::isValidUtf8(text))
  {
    text = "(not UTF-8)";
  }
  return "\"" + text + (cell.size() > 40 ? "…" : "") + "\"";
}
} // namespace

std::string lowerCase(std::string_view text)
{
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower;
}

std::string fileStart(const std::string& path, std::size_t bytes)
{
  std::ifstream in(path, std::ios::binary);
  std::string start(bytes, '\0');
  in.read(start.data(), static_cast<std::streamsize>(bytes));
  start.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
  return start;
}

CsvReader::CsvReader(std::string_view text, std::string name)
  : text_(text)
  , name_(std::move(name))
{
  if (text_.substr(0, 3) == "\xEF\xBB\xBF")
  {
    pos_ = 3; // a UTF-8 byte order mark, as spreadsheets write
  }
  std::string_view line;
  if (!nextLine(line))
  {
    throw model::FileFormatError(name_ + ": empty: expected a header line of column names");
  }
  headerLine_ = line_;
  split(line);
  for (const std::string_view column : fields_)
  {
    header_.emplace_back(column);
  }
}

bool CsvReader::nextLine(std::string_view& line)
{
  while (pos_ < text_.size())
  {
    ++line_;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos)
    {
      end = text_.size();
    }
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    if (!trimmed(line).empty())
    {
      return true;
    }
  }
  return false;
}

void CsvReader::split(std::string_view line)
{
  fields_.clear();
  // Live Link Face ends every line with a comma after its last column: not a column of its own.
  std::string_view rest = trimmed(line);
  if (!rest.empty() && rest.back() == ',')
  {
    rest.remove_suffix(1);
  }
  while (true)
  {
    const std::size_t comma = rest.find(',');
    fields_.push_back(trimmed(rest.substr(0, comma)));
    if (comma == std::string_view::npos)
    {
      break;
    }
    rest.remove_prefix(comma + 1);
  }
}

std::optional<std::size_t> CsvReader::find(std::string_view column) const
{
  const std::string wanted = lowerCase(column);
  for (std::size_t i = 0; i < header_.size(); ++i)
  {
    if (lowerCase(header_[i]) == wanted)
    {
      return i;
    }
  }
  return std::nullopt;
}

std::size_t CsvReader::require(std::string_view column, const std::string& why) const
{
  if (const auto index = find(column))
  {
    return *index;
  }
  throw model::FileFormatError(name_ + ":" + std::to_string(headerLine_) + ": no column " + std::string(column) +
                               (why.empty() ? "" : " (" + why + ")"));
}

bool CsvReader::next()
{
  std::string_view line;
  if (!nextLine(line))
  {
    return false;
  }
  split(line);
  if (fields_.size() != header_.size())
  {
    failLine(std::to_string(fields_.size()) + " fields, but the header names " + std::to_string(header_.size()) +
             " columns");
  }
  ++rows_;
  return true;
}

double CsvReader::number(std::size_t column) const
{
  double value = 0;
  if (!model::parseWhole(fields_[column], value) || !std::isfinite(value))
  {
    fail(column, "expected a number, got " + quoted(fields_[column]));
  }
  return value;
}

double CsvReader::number(std::size_t column, double bound) const
{
  const double value = number(column);
  if (std::fabs(value) > bound)
  {
    std::ostringstream range;
    range << bound;
    fail(column, "expected a number in [-" + range.str() + ", " + range.str() + "], got " + quoted(fields_[column]));
  }
  return value;
}

std::optional<double> CsvReader::numberOrMissing(std::size_t column) const
{
  if (fields_[column].empty() || lowerCase(fields_[column]) == "nan")
  {
    return std::nullopt;
  }
  return number(column);
}

void CsvReader::fail(std::size_t column, const std::string& message) const
{
  throw model::FileFormatError(name_ + ":" + std::to_string(line_) + ": column " + std::to_string(column + 1) + " (" +
                               header_[column] + "): " + message);
}

void CsvReader::failLine(const std::string& message) const
{
  throw model::FileFormatError(name_ + ":" + std::to_string(line_) + ": " + message);
}

} // namespace mien::plugin
