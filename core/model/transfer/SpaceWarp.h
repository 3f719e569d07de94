#pragma once
// A smooth map of space that carries one head onto another: a similarity (rotation, uniform
// scale, translation: Umeyama's least-squares fit of the landmarks) followed by a thin-plate
// spline (Bookstein 1989; in 3D the kernel is φ(r) = r, the biharmonic radial basis) with an affine
// part, fitted through control points. A smoothing weight per control point lets the spline pass
// near, not through, a point: landmarks are held hard, surface samples of a closest-point fit
// softly (the stiffness schedule lowers their smoothing as the fit converges).

#include <Eigen/Core>

#include <vector>

namespace mien::model
{

class SpaceWarp
{
public:
  SpaceWarp(); // the identity

  // The similarity that best maps `from` onto `to` (columns paired), with no spline.
  static SpaceWarp similarity(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to);
  // This warp's similarity, then a spline through the control points: `from` (in the space before
  // this warp) is carried to `to`; `smoothing` per point (0: through the point; the spline works
  // in coordinates scaled to the targets' extent, where 1e-3 already lets it pass near).
  SpaceWarp withSpline(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to,
                       const std::vector<float>& smoothing) const;

  Eigen::Vector3f operator()(const Eigen::Vector3f& p) const;
  Eigen::Matrix3Xf apply(const Eigen::Matrix3Xf& points) const; // in parallel
  // The derivative at p (3 x 3), for directions and the local change of size.
  Eigen::Matrix3f jacobian(const Eigen::Vector3f& p) const;
  // How much lengths grow near p: the cube root of |det J| (1 for the identity).
  float localScale(const Eigen::Vector3f& p) const;
  // A direction at p carried by the warp, unit length (the direction itself where J is singular).
  Eigen::Vector3f direction(const Eigen::Vector3f& p, const Eigen::Vector3f& d) const;

  double similarityScale() const { return scale_; }
  int controlPointCount() const { return static_cast<int>(centres_.cols()); }

private:
  // Similarity: y = scale R x + t.
  double scale_ = 1.0;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  // Spline in normalised coordinates u = (y - centre) / extent: u ↦ A u + b + Σ w_i |u − c_i|.
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double extent_ = 1.0;
  Eigen::Matrix3Xd centres_;
  Eigen::Matrix3Xd weights_;
  Eigen::Matrix3d affine_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();

  Eigen::Vector3d similarityOf(const Eigen::Vector3d& p) const { return scale_ * (rotation_ * p) + translation_; }
  Eigen::Vector3d splineOf(const Eigen::Vector3d& y) const;
};

} // namespace mien::model
