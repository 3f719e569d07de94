#pragma once
// Expression analysis (the source book's module beside expression generation): the primitive
// values with which the rig reproduces a target shape. This is what turns shapes people already
// have (a blendshape set, a scan posed like the mesh) into muscle expressions.
//
// A bounded nonlinear least-squares fit on the real model (muscles act in sequence, so the pose is
// not linear in the values): Levenberg–Marquardt with the usual ranges as bounds, the Jacobian by
// finite differences of the full pose evaluation (the kernels have kinks at the zone's edge and
// the fall-off bands, where analytic derivatives would not exist), a small pull towards neutral
// and an optional L1 weight for sparse values. docs/analysis.md has the cost and its symbols.
//
//   cost(x) = 1/(M s²) Σᵢ wᵢ |pᵢ(x) − tᵢ|²  +  α Σⱼ ((xⱼ − dⱼ)/Rⱼ)²  +  β Σⱼ |xⱼ − dⱼ|/Rⱼ
//
// with pᵢ the posed skin at the target's points, tᵢ the target, wᵢ their weights (M their sum),
// s the head's size (its bounding-box diagonal), dⱼ each primitive's default, Rⱼ its usual range.
// α and β are given relative to the target's own displacement (the first term at the rest pose),
// so they weigh the same against a wide smile and a slight twitch, on a head of any size.

#include "model/rig/Face.h"
#include "model/rig/Primitive.h"

#include <Eigen/Core>

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mien::model
{

struct FitTarget
{
  // Where the skin's vertices should be: every vertex in the mesh's order (3 × vertexCount), or,
  // with `vertices`, those vertices only (3 × vertices.size(); sparse points, a tracker's).
  Eigen::Matrix3Xf positions;
  std::vector<int> vertices;
};

struct FitOptions
{
  std::vector<std::string> free;                         // primitives to solve; empty: all
  std::map<std::string, std::pair<float, float>> bounds; // overrides of the usual ranges
  float neutralWeight = 1e-6f;                           // α above, relative (see above)
  float l1Weight = 0.0f;                                 // β above, relative
  std::vector<float> weights; // per target point, ≥ 0 (a mask: 0 leaves a point out); empty: 1
  int maxIterations = 40;
  PrimitiveValues start; // where the search begins (a warm start); empty: the defaults
  // Called after each iteration with the cost; return false to stop (the result says cancelled).
  std::function<bool(int iteration, double cost)> progress;
};

// The residual over the points of one part of the face: those each primitive group moves most
// (brow, eyes, cheeks, mouth, jaw, ...), "unmoved" for the points no primitive reaches.
struct FitRegion
{
  std::string name;
  int points = 0;
  float rms = 0;
  float max = 0;
};

// Two primitives that move the target's points alike (their Jacobian columns nearly parallel):
// the fit cannot tell them apart, so their values may differ from the ones that made the shape
// while the pose matches.
struct FitConfusion
{
  std::string first;
  std::string second;
  float similarity = 0; // |cos| of the angle between the columns
};

struct FitResult
{
  PrimitiveValues values;
  float rms = 0; // the residual in mesh units, over the points with weight > 0
  float max = 0;
  float targetRms = 0; // the target's own displacement from the rest shape, likewise
  float explained = 1; // 1 − |residual|² / |target − rest|²: the share of the displacement the fit explains
  float size = 1;      // the head's size (bounding-box diagonal)
  double cost = 0;
  int iterations = 0;
  int evaluations = 0; // poses evaluated
  bool converged = false;
  bool cancelled = false;
  std::vector<FitRegion> regions; // worst (highest rms) first
  std::vector<FitConfusion> confusable;
  std::vector<std::string> unreached; // primitives asked for that move none of the points (left at their defaults)
  std::vector<std::string> atBound;   // primitives held on a bound other than their rest value: the shape asks
                                      // for more than the bounds allow (widen them with FitOptions::bounds)
};

// Throws std::invalid_argument, naming what is wrong, when the target does not fit the face: a
// point count that is not the mesh's (or the vertices'), a vertex index out of range, a
// coordinate that is not finite, weights of the wrong count or negative, all weights zero (an
// empty mask), an unknown primitive name, bounds lo > hi.
FitResult fitExpression(const Face& face, const FitTarget& target, const FitOptions& options = {});

// A sequence of targets (a take, numbered meshes), frame by frame: each frame starts from the
// values of the one before and is pulled towards them by `smoothness` (γ, relative like α:
// γ D Σⱼ ((xⱼ − previousⱼ)/Rⱼ)²), and reuses its Jacobian while that still leads downhill.
// `progress` is called after each frame; false stops (the last result says cancelled). Every
// frame is checked before the first is fitted (the same errors as fitExpression).
std::vector<FitResult> fitSequence(const Face& face, const std::vector<FitTarget>& frames, const FitOptions& options,
                                   float smoothness = 0.0f, const std::function<bool(int frame)>& progress = {});

} // namespace mien::model
