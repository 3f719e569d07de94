#pragma once
// The document: one face with its rig, the expression library and the clips. What a project
// file (.mien) holds, and the single source of truth the application edits.

#include "Clip.h"
#include "Expression.h"
#include "Face.h"

#include <string>
#include <vector>

namespace mien
{

struct Document
{
  Face face;
  ExpressionLibrary library;
  std::vector<Clip> clips;
  // When not empty, the skin mesh lives in this OBJ file (relative to the project file) and the
  // project refers to it instead of embedding it.
  std::string meshPath;

  const Clip* findClip(const std::string& name) const;
  PrimitiveSet primitives() const { return PrimitiveSet(face.rig); }

  bool operator==(const Document&) const = default;
};

} // namespace mien
