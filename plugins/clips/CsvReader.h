#pragma once
// The take CSVs' reader (Live Link Face, OpenFace): a header of column names, then rows read one
// at a time (a take of a million frames is never held as text cells), fields split at commas and
// trimmed of blanks (OpenFace writes " AU01_r"). No quoting: neither format quotes. Every error
// is a FileFormatError "<file>:<line>: column <n> (<name>): <what was expected>".

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mien::plugin
{

class CsvReader
{
public:
  // Reads the header (the first line that is not blank). `text` must outlive the reader.
  CsvReader(std::string_view text, std::string name);

  const std::vector<std::string>& header() const { return header_; }
  // The column whose trimmed name equals `column` ignoring ASCII case.
  std::optional<std::size_t> find(std::string_view column) const;
  // The same, failing on line 1 with "no column <column>" and `why` when it is absent.
  std::size_t require(std::string_view column, const std::string& why) const;

  // The next row that is not blank; false at the end. A row with more or fewer fields than the
  // header is refused.
  bool next();
  std::string_view field(std::size_t column) const { return fields_[column]; }
  // The field as a finite number; fails naming the cell otherwise.
  double number(std::size_t column) const;
  // A number in [-bound, bound] (a cell of 1e300 parses, but is no angle or weight, and would
  // overflow a float); fails naming the cell otherwise.
  double number(std::size_t column, double bound) const;
  // The same, but an empty cell or "nan" (a frame where the tracker found no face) is nullopt.
  std::optional<double> numberOrMissing(std::size_t column) const;
  std::size_t line() const { return line_; }
  std::size_t rows() const { return rows_; } // rows read so far
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(std::size_t column, const std::string& message) const;
  [[noreturn]] void failLine(const std::string& message) const;

private:
  bool nextLine(std::string_view& line);
  void split(std::string_view line);

  std::string_view text_;
  std::string name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::size_t headerLine_ = 1;
  std::size_t rows_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string_view> fields_;
};

// Lower-case ASCII: column names are matched without case.
std::string lowerCase(std::string_view text);
// The first bytes of a file (at most `bytes`), for the importers' scores; empty when unreadable.
std::string fileStart(const std::string& path, std::size_t bytes = 4096);

} // namespace mien::plugin
