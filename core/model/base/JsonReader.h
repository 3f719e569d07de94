#pragma once
// Reading a validated JSON document field by field. Every accessor takes the JSON pointer of the
// value it reads, so an error says exactly where and what was expected:
//   "face.mien: /rig/muscles/3/zone_degrees: expected a number in (0, 90), got 120"

#include "model/base/FileFormatError.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace mien::model
{

// Parses JSON text; any failure (bad syntax, bad UTF-8, a number beyond double's range such as
// 1e999, nesting deeper than limits::maxJsonDepth) is a FileFormatError naming `sourceName`.
// The depth limit matters because copying and printing nlohmann values recurse: a file of a
// million '[' would otherwise overflow the stack.
nlohmann::ordered_json parseJsonText(const std::string& text, const std::string& sourceName);

class JsonReader
{
public:
  using Json = nlohmann::ordered_json;

  // `source` names the file in every message; an empty one leaves the message at the pointer
  // ("/keys/3/t: ..."), for a value read outside any file (curveFromJson's CurveError).
  explicit JsonReader(std::string source)
    : source_(std::move(source))
  {
  }

  [[noreturn]] void fail(const std::string& path, const std::string& message) const;
  [[noreturn]] void expected(const std::string& path, const std::string& what, const Json& got) const;

  // Fails on members other than `allowed`: a misspelt field should not be silently ignored.
  void object(const Json& value, const std::string& path, std::initializer_list<const char*> allowed) const;
  const Json& member(const Json& object, const std::string& path, const char* key) const;
  const Json* optionalMember(const Json& object, const char* key) const;
  const Json& array(const Json& value, const std::string& path, size_t maxSize) const;

  double number(const Json& value, const std::string& path) const; // finite
  float floatNumber(const Json& value, const std::string& path) const;
  float numberInRange(const Json& value, const std::string& path, float min, float max) const;
  long long integer(const Json& value, const std::string& path, long long min, long long max) const;
  std::string string(const Json& value, const std::string& path, size_t maxLength) const;
  std::string name(const Json& value, const std::string& path) const; // non-empty, <= 256
  Eigen::Vector3f vector3(const Json& value, const std::string& path) const;
  // A string among `names`, pairs of a name and the value it stands for (an enum's): its value.
  // The message lists the names.
  template <typename Names>
  auto oneOf(const Json& value, const std::string& path, const Names& names) const
    -> std::remove_cvref_t<decltype(names.begin()->second)>
  {
    if (value.is_string())
    {
      const std::string& s = value.get_ref<const std::string&>();
      for (const auto& [key, e] : names)
      {
        if (key == s)
        {
          return e;
        }
      }
    }
    std::string list;
    for (const auto& entry : names)
    {
      list += (list.empty() ? "\"" : ", \"") + std::string(entry.first) + "\"";
    }
    expected(path, "one of " + list, value);
  }

  static std::string describe(const Json& value); // a short quote of the offending value

private:
  std::string source_;
};

// A member's pointer: the key escaped as JSON pointers escape it ("~" as "~0", "/" as "~1"), so
// that an odd name still gives an unambiguous path.
inline std::string childPath(const std::string& parent, const std::string& key)
{
  std::string path = parent + "/";
  for (const char c : key)
  {
    if (c == '~')
    {
      path += "~0";
    }
    else if (c == '/')
    {
      path += "~1";
    }
    else
    {
      path += c;
    }
  }
  return path;
}
inline std::string childPath(const std::string& parent, size_t index)
{
  return parent + "/" + std::to_string(index);
}

} // namespace mien::model
