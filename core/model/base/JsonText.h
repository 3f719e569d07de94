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

// `text` as UTF-8: itself when it is UTF-8 already, else read as Latin-1 (ISO 8859-1, what older
// exporters write: each byte its own code point), and `*wasLatin1` (when given) says which. The
// one rule for names read from files of any format, so that a name matches itself everywhere
// (an OBJ's `usemtl` and its MTL's `newmtl`, an FBX's material).
std::string asUtf8(std::string_view text, bool* wasLatin1 = nullptr);

} // namespace mien::model
