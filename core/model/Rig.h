#pragma once
// The rig: what moves the face. Waters' linear muscles (in order: they act one after another),
// the jaw hinge and the eyelid pivots (rotating their weighted tags), the eyeballs (rotating
// about their centres) and the head (rotating everything about the neck pivot, last).

#include "LinearMuscle.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mien
{

// A rotation of a tagged region about an axis through a point; positive angles follow the
// right-hand rule about `axis`.
struct TagRotation
{
  Eigen::Vector3f pivot = Eigen::Vector3f::Zero();
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();
  std::string tag;

  bool operator==(const TagRotation&) const = default;
};

struct Rig
{
  std::vector<LinearMuscle> muscles;
  TagRotation jaw{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "jaw"};
  TagRotation leftEyelid{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "left_eyelid"};
  TagRotation rightEyelid{Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitX(), "right_eyelid"};
  Eigen::Vector3f leftEyeCentre = Eigen::Vector3f::Zero();
  Eigen::Vector3f rightEyeCentre = Eigen::Vector3f::Zero();
  Eigen::Vector3f neckPivot = Eigen::Vector3f::Zero();

  int findMuscle(const std::string& name) const; // -1 when absent
  bool operator==(const Rig&) const = default;
};

} // namespace mien
