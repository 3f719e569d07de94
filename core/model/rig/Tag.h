#pragma once
// Tags: named, weighted vertex groups (the book's TAG points for the jaw and the eyelids).
// A weight in 0..1 scales the rotation a vertex receives, so a rotated region blends into the
// skin around it; weight 1 everywhere reproduces the book's all-or-nothing tags.

#include <optional>
#include <string>
#include <vector>

namespace mien::model
{

struct Tag
{
  std::string name;
  std::vector<int> vertices;  // distinct vertex indices
  std::vector<float> weights; // one per vertex, in [0, 1]

  bool operator==(const Tag&) const = default;
};

// The well-known tag names the rig refers to by default.
namespace tagnames
{
inline constexpr const char* jaw = "jaw";
inline constexpr const char* leftEyelid = "left_eyelid";
inline constexpr const char* rightEyelid = "right_eyelid";
// How far each vertex resists the muscles (1: they do not move it; see muscleShares in Face.h).
inline constexpr const char* muscleHold = "muscle_hold";
} // namespace tagnames

class TagSet
{
public:
  const std::vector<Tag>& tags() const { return tags_; }
  std::vector<Tag>& tags() { return tags_; }
  const Tag* find(const std::string& name) const;
  Tag* find(const std::string& name);
  // Adds or replaces the tag of that name.
  void set(Tag tag);
  bool remove(const std::string& name);

  bool operator==(const TagSet&) const = default;

private:
  std::vector<Tag> tags_;
};

} // namespace mien::model
