#pragma once
// Internal to the head generator (a detail, not model API): the eye openings. Which grid cells
// the almond-shaped openings cut, and the fit of the skin around them to the eyeballs: rims
// snapped onto the almond, the skin nearby wrapped onto a spheroid about each eye centre, which
// the lids keep to as they turn.

#include "model/generator/HeadGrid.h"

#include <Eigen/Core>

#include <vector>

namespace mien::model::detail
{

struct EyeFit
{
  float centreZ;   // eye centres at (±eyeX, 0, centreZ)
  float wrapX;     // the spheroid's half-length along x
  float wrapUpper; // its radius above the eye (upper lid) and below (lower lid)
  float wrapLower;
};

// The wrap's radius at height dy from the eye centre: the upper lid's above, the lower's below.
float wrapRadius(const EyeFit& fit, float dy);
// Elliptic radius of (dx, dy) in the almond: 1 on the rim.
float almondRadius(const HeadBuilder& h, float dx, float dy);

// Eye openings: the grid cells (r * columns + c) whose centre falls inside an almond, made into
// a single hole per eye.
std::vector<char> eyeCutCells(const HeadBuilder& h, const HeadGrid& grid, const std::vector<Eigen::Vector3f>& points);

// Fits the skin to the eyes: `kept` are the triangles' corners that stay, `cut` those of the
// cells the openings removed; the vertices on both are the rims.
EyeFit fitEyes(const HeadBuilder& h, std::vector<Eigen::Vector3f>& points, const std::vector<int>& kept,
               const std::vector<int>& cut);

// The angle (about x through the eye centre) from the upper rim down to the lower rim at dx
// along the eye: what the upper lid turns through to close there. Zero at the corners.
float closingAngle(const HeadBuilder& h, const EyeFit& fit, float dx);

} // namespace mien::model::detail
