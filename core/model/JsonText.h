#pragma once
// JSON text the way project files want it: stable, diff-friendly and exact.
// - floats are written with the fewest digits that read back as the same float (so 0.1f is
//   "0.1", not "0.10000000149011612"), which makes save -> load -> save byte-identical;
// - arrays of plain numbers stay on one line (one vertex per line), everything else is indented.

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>

namespace mien
{

// A JSON number that prints as the shortest decimal of `value` and reads back as `value`.
nlohmann::ordered_json jsonFloat(float value);

void writeJson(std::ostream& out, const nlohmann::ordered_json& value);
std::string toJsonText(const nlohmann::ordered_json& value);

} // namespace mien
