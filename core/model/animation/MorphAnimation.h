#pragma once
// A file's animation of its morph-target weights (a glTF animation with a "weights" channel, an
// FBX blend-shape channel), as an importer brings it: keys at times, a weight per target at each.
// Not a clip (clips animate primitives); expression analysis turns it into one, frame by frame
// (`mien analyze --animation NAME`).

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mien::model
{

struct MorphAnimation
{
  std::string name;
  std::vector<double> times; // seconds, ascending
  Eigen::MatrixXf weights;   // one row per morph target of the face (in its order), one column per key
};

// The weights at `time`, linear between the keys, held before the first and after the last.
Eigen::VectorXf morphWeightsAt(const MorphAnimation& animation, double time);

} // namespace mien::model
