#include "model/base/JsonText.h"

#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>

namespace mien::model
{

nlohmann::ordered_json jsonFloat(float value)
{
  // The range test comes first: converting a float beyond int's range to int is undefined
  // (found by fuzzing, with a coordinate of 7.8e10).
  if (value > -1e9f && value < 1e9f && value == static_cast<float>(static_cast<int>(value)))
  {
    // -0 keeps its sign (as "-0.0") so that it survives a round trip.
    return std::signbit(value) && value == 0.0f ? nlohmann::ordered_json(-0.0)
                                                : nlohmann::ordered_json(static_cast<int>(value));
  }
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec == std::errc())
  {
    double shortest = 0;
    std::from_chars(buffer, end, shortest);
    // The closest double to the float's shortest decimal nearly always rounds back to the float
    // and prints as that decimal; where it would not, keep the exact value.
    if (static_cast<float>(shortest) == value)
    {
      return shortest;
    }
  }
  return static_cast<double>(value);
}

namespace
{

bool isFlatNumberArray(const nlohmann::ordered_json& value)
{
  if (!value.is_array() || value.empty())
  {
    return false;
  }
  for (const auto& item : value)
  {
    if (!item.is_number())
    {
      return false;
    }
  }
  return true;
}

void write(std::ostream& out, const nlohmann::ordered_json& value, int indent)
{
  const std::string pad(static_cast<size_t>(indent + 2), ' ');
  if (isFlatNumberArray(value))
  {
    out << value.dump();
    return;
  }
  if (value.is_array() && !value.empty())
  {
    out << "[\n";
    for (size_t i = 0; i < value.size(); ++i)
    {
      out << pad;
      write(out, value[i], indent + 2);
      out << (i + 1 < value.size() ? ",\n" : "\n");
    }
    out << std::string(static_cast<size_t>(indent), ' ') << ']';
    return;
  }
  if (value.is_object() && !value.empty())
  {
    out << "{\n";
    size_t i = 0;
    for (const auto& [key, item] : value.items())
    {
      out << pad << nlohmann::ordered_json(key).dump() << ": ";
      write(out, item, indent + 2);
      out << (++i < value.size() ? ",\n" : "\n");
    }
    out << std::string(static_cast<size_t>(indent), ' ') << '}';
    return;
  }
  out << value.dump();
}

} // namespace

void writeJson(std::ostream& out, const nlohmann::ordered_json& value)
{
  write(out, value, 0);
  out << '\n';
}

std::string toJsonText(const nlohmann::ordered_json& value)
{
  std::ostringstream out;
  writeJson(out, value);
  return out.str();
}

bool isValidUtf8(std::string_view text)
{
  size_t i = 0;
  while (i < text.size())
  {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    size_t length = 0;
    char32_t code = 0;
    if (c < 0x80)
    {
      ++i;
      continue;
    }
    if ((c & 0xE0) == 0xC0)
    {
      length = 2;
      code = c & 0x1F;
    }
    else if ((c & 0xF0) == 0xE0)
    {
      length = 3;
      code = c & 0x0F;
    }
    else if ((c & 0xF8) == 0xF0)
    {
      length = 4;
      code = c & 0x07;
    }
    else
    {
      return false;
    }
    if (i + length > text.size())
    {
      return false;
    }
    for (size_t k = 1; k < length; ++k)
    {
      if ((byte(i + k) & 0xC0) != 0x80)
      {
        return false;
      }
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    static constexpr char32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
    {
      return false;
    }
    i += length;
  }
  return true;
}

std::string asUtf8(std::string_view text, bool* wasLatin1)
{
  const bool utf8 = isValidUtf8(text);
  if (wasLatin1 != nullptr)
  {
    *wasLatin1 = !utf8;
  }
  if (utf8)
  {
    return std::string(text);
  }
  std::string out;
  out.reserve(2 * text.size());
  for (const char c : text)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80)
    {
      out.push_back(c);
    }
    else
    {
      out.push_back(static_cast<char>(0xC0 | (byte >> 6)));
      out.push_back(static_cast<char>(0x80 | (byte & 0x3F)));
    }
  }
  return out;
}

} // namespace mien::model
