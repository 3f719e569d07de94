#include "model/transfer/SpaceWarp.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

namespace mien::model
{

SpaceWarp::SpaceWarp() = default;

SpaceWarp SpaceWarp::similarity(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to)
{
  if (from.cols() != to.cols() || from.cols() < 3)
  {
    throw std::invalid_argument("a similarity needs at least 3 paired points");
  }
  const Eigen::Matrix4d t = Eigen::umeyama(from.cast<double>(), to.cast<double>(), true);
  SpaceWarp w;
  const Eigen::Matrix3d sr = t.topLeftCorner<3, 3>();
  w.scale_ = std::cbrt(sr.determinant());
  if (!(w.scale_ > 0.0) || !std::isfinite(w.scale_))
  {
    throw std::invalid_argument("the points give no similarity (they coincide or lie on a line)");
  }
  w.rotation_ = sr / w.scale_;
  w.translation_ = t.topRightCorner<3, 1>();
  return w;
}

SpaceWarp SpaceWarp::withSpline(const Eigen::Matrix3Xf& from, const Eigen::Matrix3Xf& to,
                                const std::vector<float>& smoothing) const
{
  const Eigen::Index n = from.cols();
  if (to.cols() != n || static_cast<Eigen::Index>(smoothing.size()) != n || n < 4)
  {
    throw std::invalid_argument("a spline needs at least 4 paired points, each with its smoothing");
  }
  SpaceWarp w = *this;
  // The spline acts after the similarity, in coordinates normalised by the targets' extent, so
  // the system is well conditioned whatever the units (millimetres, centimetres, metres).
  Eigen::Matrix3Xd y(3, n);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    y.col(i) = similarityOf(from.col(i).cast<double>());
  }
  const Eigen::Matrix3Xd target = to.cast<double>();
  w.centre_ = target.rowwise().mean();
  const Eigen::Vector3d lo = target.rowwise().minCoeff(), hi = target.rowwise().maxCoeff();
  w.extent_ = std::max((hi - lo).norm(), 1e-30);
  const Eigen::Matrix3Xd u = (y.colwise() - w.centre_) / w.extent_;
  const Eigen::Matrix3Xd v = (target.colwise() - w.centre_) / w.extent_;
  // [K + Λ  P] [W]   [V]
  // [Pᵀ     0] [a] = [0],  P = [u 1]
  Eigen::MatrixXd system = Eigen::MatrixXd::Zero(n + 4, n + 4);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    for (Eigen::Index j = 0; j < i; ++j)
    {
      const double r = (u.col(i) - u.col(j)).norm();
      system(i, j) = system(j, i) = r;
    }
    // φ(r) = r gives a conditionally negative definite matrix: smoothing is subtracted (Wahba's
    // K + λI for the kernel −r), else it drives the system towards singular as it grows.
    system(i, i) = -smoothing[static_cast<size_t>(i)];
    system.block<1, 3>(i, n) = u.col(i).transpose();
    system(i, n + 3) = 1.0;
    system.block<3, 1>(n, i) = u.col(i);
    system(n + 3, i) = 1.0;
  }
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n + 4, 3);
  rhs.topRows(n) = v.transpose();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(system);
  const Eigen::MatrixXd solution = lu.solve(rhs);
  if (!solution.allFinite())
  {
    throw std::invalid_argument("the control points give no spline (they lie in a plane)");
  }
  w.centres_ = u;
  w.weights_ = solution.topRows(n).transpose();
  w.affine_ = solution.middleRows(n, 3).transpose();
  w.offset_ = solution.row(n + 3).transpose();
  return w;
}

Eigen::Vector3d SpaceWarp::splineOf(const Eigen::Vector3d& y) const
{
  if (centres_.cols() == 0)
  {
    return y;
  }
  const Eigen::Vector3d u = (y - centre_) / extent_;
  Eigen::Vector3d out = affine_ * u + offset_;
  for (Eigen::Index i = 0; i < centres_.cols(); ++i)
  {
    out += weights_.col(i) * (u - centres_.col(i)).norm();
  }
  return centre_ + extent_ * out;
}

Eigen::Vector3f SpaceWarp::operator()(const Eigen::Vector3f& p) const
{
  return splineOf(similarityOf(p.cast<double>())).cast<float>();
}

Eigen::Matrix3Xf SpaceWarp::apply(const Eigen::Matrix3Xf& points) const
{
  Eigen::Matrix3Xf out(3, points.cols());
  tbb::parallel_for(tbb::blocked_range<Eigen::Index>(0, points.cols(), 256), [&](const auto& range) {
    for (Eigen::Index i = range.begin(); i != range.end(); ++i)
    {
      out.col(i) = (*this)(points.col(i));
    }
  });
  return out;
}

Eigen::Matrix3f SpaceWarp::jacobian(const Eigen::Vector3f& p) const
{
  // d/dp = J_spline(y) · scale R; J_spline = A + Σ w_i (u − c_i)ᵀ / |u − c_i| (the extent cancels).
  const Eigen::Vector3d y = similarityOf(p.cast<double>());
  Eigen::Matrix3d spline = Eigen::Matrix3d::Identity();
  if (centres_.cols() > 0)
  {
    const Eigen::Vector3d u = (y - centre_) / extent_;
    spline = affine_;
    for (Eigen::Index i = 0; i < centres_.cols(); ++i)
    {
      const Eigen::Vector3d d = u - centres_.col(i);
      const double r = d.norm();
      if (r > 1e-12)
      {
        spline += weights_.col(i) * (d / r).transpose();
      }
    }
  }
  return (spline * scale_ * rotation_).cast<float>();
}

float SpaceWarp::localScale(const Eigen::Vector3f& p) const
{
  const float det = jacobian(p).determinant();
  return std::isfinite(det) && det != 0.0f ? std::cbrt(std::abs(det)) : static_cast<float>(scale_);
}

Eigen::Vector3f SpaceWarp::direction(const Eigen::Vector3f& p, const Eigen::Vector3f& d) const
{
  const Eigen::Vector3f carried = jacobian(p) * d;
  const float length = carried.norm();
  return length > 0.0f && std::isfinite(length) ? Eigen::Vector3f(carried / length) : d.normalized();
}

} // namespace mien::model
