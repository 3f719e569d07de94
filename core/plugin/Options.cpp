#include "plugin/Options.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mien::plugin
{

std::pair<std::string, std::string> splitOption(const std::string& assignment)
{
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
  {
    throw std::invalid_argument("option '" + assignment + "': expected NAME=VALUE");
  }
  return {assignment.substr(0, equals), assignment.substr(equals + 1)};
}

bool parseBool(const std::string& text, bool& value)
{
  if (text == "true" || text == "1" || text == "yes" || text == "on")
  {
    value = true;
    return true;
  }
  if (text == "false" || text == "0" || text == "no" || text == "off")
  {
    value = false;
    return true;
  }
  return false;
}

bool parseInteger(const std::string& text, long long& value)
{
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && stop == end;
}

bool parseNumber(const std::string& text, double& value)
{
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && stop == end && std::isfinite(value);
}

namespace
{

bool parses(const std::string& type, const std::string& text)
{
  bool b = false;
  long long i = 0;
  double d = 0.0;
  if (type == "bool")
  {
    return parseBool(text, b);
  }
  if (type == "int")
  {
    return parseInteger(text, i);
  }
  if (type == "float")
  {
    return parseNumber(text, d);
  }
  return type == "string";
}

const char* expected(const std::string& type)
{
  if (type == "bool")
  {
    return "true or false";
  }
  if (type == "int")
  {
    return "a whole number";
  }
  return "a finite number";
}

} // namespace

Options Options::resolve(const std::vector<OptionSpec>& specs, const OptionText& given, const std::string& owner)
{
  Options options;
  for (const OptionSpec& spec : specs)
  {
    options.values_[spec.name] = {spec.type, spec.defaultValue};
  }
  for (const auto& [name, text] : given)
  {
    const auto found = options.values_.find(name);
    if (found == options.values_.end())
    {
      std::string known;
      for (const OptionSpec& spec : specs)
      {
        known += (known.empty() ? "" : ", ") + spec.name;
      }
      throw std::invalid_argument(owner + ": no option '" + name + "' (" +
                                  (known.empty() ? "it takes no options" : "its options: " + known) + ")");
    }
    if (!parses(found->second.first, text))
    {
      throw std::invalid_argument(owner + ": option '" + name + "': '" + text + "' is not " +
                                  expected(found->second.first));
    }
    found->second.second = text;
  }
  return options;
}

const std::string& Options::raw(const std::string& name, const char* type) const
{
  const auto found = values_.find(name);
  if (found == values_.end() || found->second.first != type)
  {
    throw std::logic_error("option '" + name + "' is not declared as " + type);
  }
  return found->second.second;
}

bool Options::flag(const std::string& name) const
{
  bool value = false;
  parseBool(raw(name, "bool"), value);
  return value;
}

long long Options::integer(const std::string& name) const
{
  long long value = 0;
  parseInteger(raw(name, "int"), value);
  return value;
}

double Options::number(const std::string& name) const
{
  double value = 0.0;
  parseNumber(raw(name, "float"), value);
  return value;
}

const std::string& Options::text(const std::string& name) const
{
  return raw(name, "string");
}

} // namespace mien::plugin
