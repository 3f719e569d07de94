#pragma once
// The message a project's text is refused with, read as "bad.mien"; "no error" when it loads.

#include "model/base/FileFormatError.h"
#include "model/formats/ProjectFile.h"

#include <string>

namespace mien::testing
{

inline std::string projectErrorFor(const std::string& text)
{
  try
  {
    model::parseProject(text, "bad.mien", ".");
  }
  catch (const model::FileFormatError& e)
  {
    return e.what();
  }
  return "no error";
}

} // namespace mien::testing
