#pragma once
// Plugin options: declared by an importer or exporter as data (OptionSpec), given by the user as
// text ("name=value" on the command line, a generated dialog in the workstation), and checked
// once against the declaration before the plugin sees them, so a plugin reads typed values and
// never parses text itself.

#include <map>
#include <string>
#include <vector>

namespace mien::plugin
{

// An option declared as data, so the GUI and the command line can build their controls.
struct OptionSpec
{
  std::string name;
  std::string type; // "bool", "int", "float", "string"
  std::string defaultValue;
  std::string help;
};

// What the user typed, by option name.
using OptionText = std::map<std::string, std::string>;

// Splits "name=value" (the command line's form). Throws std::invalid_argument without an '='.
std::pair<std::string, std::string> splitOption(const std::string& assignment);

// The checked values of one plugin's options: every declared option has a value (given or the
// default). Reading an option that was not declared is a programming error (std::logic_error).
class Options
{
public:
  Options() = default;
  // Throws std::invalid_argument naming `owner` and the option when a name is not declared
  // (listing the declared ones) or a value does not parse as the declared type.
  static Options resolve(const std::vector<OptionSpec>& specs, const OptionText& given, const std::string& owner);

  bool flag(const std::string& name) const;
  long long integer(const std::string& name) const;
  double number(const std::string& name) const;
  const std::string& text(const std::string& name) const;

private:
  const std::string& raw(const std::string& name, const char* type) const;

  std::map<std::string, std::pair<std::string, std::string>> values_; // name -> (type, text)
};

// Parsers shared by resolve() and the GUI's controls; each returns false on malformed text.
bool parseBool(const std::string& text, bool& value);
bool parseInteger(const std::string& text, long long& value);
bool parseNumber(const std::string& text, double& value);

} // namespace mien::plugin
