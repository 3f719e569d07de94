#pragma once
// JSON text the way project files want it: stable, diff-friendly and exact.
// - floats are written with the fewest digits that read back as the same float (so 0.1f is
//   "0.1", not "0.10000000149011612"), which makes save -> load -> save byte-identical;
// - arrays of plain numbers stay on one line (one vertex per line), everything else is indented.

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>
#include <string_view>

namespace mien::model
{

// A JSON number that prints as the shortest decimal of `value` and reads back as `value`.
nlohmann::ordered_json jsonFloat(float value);

void writeJson(std::ostream& out, const nlohmann::ordered_json& value);
std::string toJsonText(const nlohmann::ordered_json& value);

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or code points beyond
// U+10FFFF). nlohmann's dump() throws on anything else, so text from a non-JSON reader is
// checked before it can reach a saved project.
bool isValidUtf8(std::string_view text);

} // namespace mien::model
