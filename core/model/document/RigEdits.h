#pragma once
// Edits of a rig that touch more than one muscle or more than the rig: mirroring a muscle to
// the other side of the face, renaming a primitive everywhere it is referred to, and brush
// painting of tag weights. Pure functions on model values, so the workstation's undo commands
// and the tests share them.

#include "model/animation/Clip.h"
#include "model/animation/Expression.h"
#include "model/rig/Rig.h"
#include "model/rig/Tag.h"

#include <string>
#include <vector>

namespace mien::model
{

// "Left_Zygomatic_Major" <-> "Right_Zygomatic_Major" (also "left_"/"right_", "L_"/"R_"); a name
// with no side prefix gets "Right_"/"Left_" by `side`.
std::string mirroredMuscleName(const std::string& name, Side side);

// The muscle reflected across the x = 0 plane, on the other side, named by mirroredMuscleName.
Muscle mirroredMuscle(const Muscle& muscle);

// Creates or updates muscle `index`'s partner so that it mirrors it; links the two by name.
// Returns the partner's index. A centre muscle (on the midline) is its own mirror: unchanged.
int mirrorMuscle(Rig& rig, int index);

// After muscle `index` moved, moves its partner (if it has one) to the mirrored place.
void followPartner(Rig& rig, int index);

// Renames muscle `index` to `to` in the rig: the muscle, its partner's link to it and the
// wrinkles it drives (the expressions, curves and pose that name it: renameReferences).
void renameMuscle(Rig& rig, int index, const std::string& to);

// Removes muscle `index` from the rig, with its partner's link to it and the wrinkles it drove.
void removeMuscle(Rig& rig, int index);

// Renames a primitive in everything that refers to it by name: expressions, clip curves and
// a pose. Throws std::invalid_argument when `to` is empty or already used in one of them.
void renameReferences(const std::string& from, const std::string& to, ExpressionLibrary& library,
                      std::vector<Clip>& clips, Expression& pose);

// Paints `strength` into the tag (creating it when absent): weights rise towards 1 (or fall
// towards 0 when erasing) by the strength at each vertex; vertices that reach 0 leave the tag.
void paintTag(TagSet& tags, const std::string& tag, const std::vector<int>& vertices,
              const std::vector<float>& strength, bool erase);

// Each tagged vertex's weight averaged with its neighbours' (untagged neighbours count 0),
// `iterations` times: softens the border between a rotated region and the skin around it.
void smoothTag(TagSet& tags, const std::string& tag, const std::vector<std::vector<int>>& neighbours,
               int iterations = 1);

} // namespace mien::model
