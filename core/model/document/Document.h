#pragma once
// The document: one face with its rig, the expression library, the clips and the working pose.
// What a project file (.mien) holds, and the single source of truth the application edits.

#include "model/animation/Clip.h"
#include "model/animation/Expression.h"
#include "model/rig/Face.h"
#include "model/vocabulary/VocabularyOverrides.h"

#include <string>
#include <vector>

namespace mien::model
{

struct Document
{
  Face face;
  ExpressionLibrary library;
  std::vector<Clip> clips;
  // The working pose: the primitive values being edited (by name; absent means the default,
  // and a value equal to its default is not kept). Saved with the project, so that a reopened
  // or recovered document shows the face as it was left.
  Expression pose;
  // The project's own weights for units of the built-in vocabulary layers (edited in the
  // workstation); empty: the built-in layers as they are. projectVocabularies() applies them.
  VocabularyOverrides vocabularies;
  // When not empty, the skin mesh lives in this OBJ file (relative to the project file) and the
  // project refers to it instead of embedding it.
  std::string meshPath;

  const Clip* findClip(const std::string& name) const;
  // Builds the rig's primitives afresh (a name and a few strings each): keep the result rather
  // than calling it per value. The workstation's Session keeps one, rebuilt when the rig's set
  // of primitives changes.
  PrimitiveSet buildPrimitives() const { return PrimitiveSet(face.rig); }

  bool operator==(const Document&) const = default;
};

} // namespace mien::model
