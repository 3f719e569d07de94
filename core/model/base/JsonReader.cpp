#include "model/base/JsonReader.h"

#include "model/base/JsonText.h"
#include "model/base/Limits.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <unordered_set>
#include <vector>

namespace mien::model
{

namespace
{
struct TooDeep
{
};
struct DuplicateKey
{
  std::string key;
};
} // namespace

nlohmann::ordered_json parseJsonText(const std::string& text, const std::string& sourceName)
{
  using Json = nlohmann::ordered_json;
  // Called as each value starts; `depth` counts the enclosing containers. It also keeps the keys
  // of each open object: nlohmann keeps the last of two equal keys silently, and a file that says
  // one thing twice is ambiguous (which landmark, which muscle field?), so it is refused.
  std::vector<std::unordered_set<std::string>> openKeys;
  const Json::parser_callback_t check = [&openKeys](int depth, Json::parse_event_t event, Json& parsed) {
    if ((event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start) &&
        depth >= static_cast<int>(limits::maxJsonDepth))
    {
      throw TooDeep{};
    }
    if (event == Json::parse_event_t::object_start)
    {
      openKeys.emplace_back();
    }
    else if (event == Json::parse_event_t::object_end && !openKeys.empty())
    {
      openKeys.pop_back();
    }
    else if (event == Json::parse_event_t::key && !openKeys.empty() && parsed.is_string())
    {
      auto& keys = openKeys.back();
      const std::string& key = parsed.get_ref<const std::string&>();
      if (!keys.insert(key).second)
      {
        throw DuplicateKey{key};
      }
    }
    return true;
  };
  try
  {
    return Json::parse(text, check);
  }
  catch (const TooDeep&)
  {
    throw FileFormatError(sourceName + ": not valid JSON: nested deeper than " + std::to_string(limits::maxJsonDepth) +
                          " levels");
  }
  catch (const DuplicateKey& d)
  {
    throw FileFormatError(sourceName + ": the key \"" + (isValidUtf8(d.key) ? d.key : std::string("(not UTF-8)")) +
                          "\" appears twice in one object; say each thing once");
  }
  catch (const Json::exception& e)
  {
    // parse_error, and out_of_range for a number beyond double's range ("1e999"). nlohmann's
    // message already says "at line L, column C"; drop its "[json.exception...]" tag.
    std::string message = e.what();
    if (const size_t close = message.find("] "); close != std::string::npos)
    {
      message = message.substr(close + 2);
    }
    // The message quotes what was last read, which may be the bad bytes themselves: shown as
    // \xNN, the message stays valid UTF-8 (printable anywhere, storable in JSON).
    if (!isValidUtf8(message))
    {
      std::string escaped;
      for (const char c : message)
      {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x80)
        {
          escaped += c;
        }
        else
        {
          static constexpr char hex[] = "0123456789ABCDEF";
          escaped += {'\\', 'x', hex[byte >> 4], hex[byte & 15]};
        }
      }
      message = std::move(escaped);
    }
    throw FileFormatError(sourceName + ": not valid JSON: " + message);
  }
}

void JsonReader::fail(const std::string& path, const std::string& message) const
{
  throw FileFormatError((source_.empty() ? "" : source_ + ": ") + (path.empty() ? "/" : path) + ": " + message);
}

void JsonReader::expected(const std::string& path, const std::string& what, const Json& got) const
{
  fail(path, "expected " + what + ", got " + describe(got));
}

std::string JsonReader::describe(const Json& value)
{
  if (value.is_object())
  {
    return "an object";
  }
  if (value.is_array())
  {
    return "an array of " + std::to_string(value.size());
  }
  if (value.is_null())
  {
    return "null";
  }
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 40)
  {
    text = text.substr(0, 37) + "...";
  }
  return text;
}

void JsonReader::object(const Json& value, const std::string& path, std::initializer_list<const char*> allowed) const
{
  if (!value.is_object())
  {
    expected(path, "an object", value);
  }
  for (const auto& item : value.items())
  {
    // Not a structured binding: clang 14 (the fuzz preset) cannot capture one in a lambda.
    const std::string& key = item.key();
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
    if (!known)
    {
      std::string list;
      for (const char* a : allowed)
      {
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      fail(childPath(path, key), "unknown field (expected one of: " + list + ")");
    }
  }
}

const JsonReader::Json& JsonReader::member(const Json& object, const std::string& path, const char* key) const
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    fail(childPath(path, key), "missing");
  }
  return *it;
}

const JsonReader::Json* JsonReader::optionalMember(const Json& object, const char* key) const
{
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const JsonReader::Json& JsonReader::array(const Json& value, const std::string& path, size_t maxSize) const
{
  if (!value.is_array())
  {
    expected(path, "an array", value);
  }
  if (value.size() > maxSize)
  {
    fail(path, "too many entries: " + std::to_string(value.size()) + " (the limit is " + std::to_string(maxSize) + ")");
  }
  return value;
}

double JsonReader::number(const Json& value, const std::string& path) const
{
  if (!value.is_number())
  {
    expected(path, "a number", value);
  }
  const double d = value.get<double>();
  if (!std::isfinite(d))
  {
    expected(path, "a finite number", value);
  }
  return d;
}

float JsonReader::floatNumber(const Json& value, const std::string& path) const
{
  const double d = number(value, path);
  if (std::fabs(d) > 1e30)
  {
    expected(path, "a number of at most 1e30 in magnitude", value);
  }
  return static_cast<float>(d);
}

float JsonReader::numberInRange(const Json& value, const std::string& path, float min, float max) const
{
  const float f = floatNumber(value, path);
  if (f < min || f > max)
  {
    std::ostringstream what;
    what << "a number in [" << min << ", " << max << "]";
    expected(path, what.str(), value);
  }
  return f;
}

long long JsonReader::integer(const Json& value, const std::string& path, long long min, long long max) const
{
  if (!value.is_number_integer())
  {
    expected(path, "an integer", value);
  }
  const bool isUnsigned = value.is_number_unsigned();
  const long long i =
    isUnsigned ? static_cast<long long>(std::min<unsigned long long>(value.get<unsigned long long>(), 1ull << 62))
               : value.get<long long>();
  if (i < min || i > max)
  {
    expected(path, "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", value);
  }
  return i;
}

std::string JsonReader::string(const Json& value, const std::string& path, size_t maxLength) const
{
  if (!value.is_string())
  {
    expected(path, "a string", value);
  }
  const auto& s = value.get_ref<const std::string&>();
  if (s.size() > maxLength)
  {
    fail(path,
         "string too long: " + std::to_string(s.size()) + " bytes (the limit is " + std::to_string(maxLength) + ")");
  }
  return s;
}

std::string JsonReader::name(const Json& value, const std::string& path) const
{
  std::string s = string(value, path, limits::maxNameBytes);
  if (s.empty())
  {
    fail(path, "expected a non-empty name");
  }
  return s;
}

Eigen::Vector3f JsonReader::vector3(const Json& value, const std::string& path) const
{
  if (!value.is_array() || value.size() != 3)
  {
    expected(path, "an array of 3 numbers [x, y, z]", value);
  }
  return {floatNumber(value[0], childPath(path, 0)), floatNumber(value[1], childPath(path, 1)),
          floatNumber(value[2], childPath(path, 2))};
}

} // namespace mien::model
