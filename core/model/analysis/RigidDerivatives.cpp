#include "model/analysis/RigidDerivatives.h"

#include <Eigen/Geometry>

#include <numbers>
#include <unordered_map>

namespace mien::model
{

namespace
{

constexpr double degree = std::numbers::pi / 180.0;

// A hinge's tag weights by vertex (a vertex not in the tag does not turn).
std::unordered_map<int, double> weightsOf(const Face& face, const TagRotation& hinge)
{
  std::unordered_map<int, double> weights;
  const Tag* tag = face.tags.find(hinge.tag);
  if (tag == nullptr || hinge.axis.squaredNorm() == 0.0f)
  {
    return weights;
  }
  for (size_t i = 0; i < tag->vertices.size(); ++i)
  {
    if (tag->weights[i] != 0.0f)
    {
      weights[tag->vertices[i]] = tag->weights[i];
    }
  }
  return weights;
}

} // namespace

PrimitiveValues musclesOnly(const Face& face, PrimitiveValues values)
{
  const PrimitiveLayout layout(face.rig);
  for (const PrimitiveKind kind : rigidKinds)
  {
    values[static_cast<size_t>(layout.of(kind))] = 0.0f;
  }
  values[static_cast<size_t>(layout.of(PrimitiveKind::LeftEyeX))] = 0.0f;
  values[static_cast<size_t>(layout.of(PrimitiveKind::RightEyeX))] = 0.0f;
  return values;
}

std::vector<Eigen::Matrix3Xd> rigidDerivatives(const Face& face, const PrimitiveValues& values,
                                               const Eigen::Matrix3Xf& muscled, const std::vector<int>& points,
                                               Eigen::Matrix3Xd* posed)
{
  const PrimitiveLayout layout(face.rig);
  const auto count = static_cast<Eigen::Index>(points.size());
  std::vector<Eigen::Matrix3Xd> d(std::size(rigidKinds), Eigen::Matrix3Xd::Zero(3, count));
  Eigen::Matrix3Xd p(3, count);
  for (Eigen::Index i = 0; i < count; ++i)
  {
    p.col(i) = muscled.col(points[static_cast<size_t>(i)]).cast<double>();
  }

  // The hinges, in the pose's order: each turns its tagged points, and the derivatives found so far
  // with them.
  const TagRotation* hinges[] = {&face.rig.jaw, &face.rig.leftEyelid, &face.rig.rightEyelid};
  for (size_t k = 0; k < 3; ++k)
  {
    const TagRotation& hinge = *hinges[k];
    const std::unordered_map<int, double> weights = weightsOf(face, hinge);
    if (weights.empty())
    {
      continue;
    }
    const Eigen::Vector3d u = hinge.axis.cast<double>().normalized();
    const Eigen::Vector3d c = hinge.pivot.cast<double>();
    // The lids follow the gaze's pitch (Rig::lidsFollowGaze): the turn is the lid's value and that
    // share of its eye's, as the pose makes it (RigidTransforms.cpp, fixedValues).
    const PrimitiveKind eye = k == 1 ? PrimitiveKind::LeftEyeX : PrimitiveKind::RightEyeX;
    const double follow = k == 0 ? 0.0 : face.rig.lidsFollowGaze * values[static_cast<size_t>(layout.of(eye))];
    const double angle = degree * (values[static_cast<size_t>(layout.of(rigidKinds[k]))] + follow);
    for (Eigen::Index i = 0; i < count; ++i)
    {
      const auto w = weights.find(points[static_cast<size_t>(i)]);
      if (w == weights.end())
      {
        continue;
      }
      const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle * w->second, u).toRotationMatrix();
      p.col(i) = c + turn * (p.col(i) - c);
      for (size_t earlier = 0; earlier < k; ++earlier)
      {
        d[earlier].col(i) = turn * d[earlier].col(i);
      }
      d[k].col(i) = degree * w->second * u.cross(p.col(i) - c);
    }
  }

  // The head about the neck: R = R_y(b) R_x(a).
  const double a = degree * values[static_cast<size_t>(layout.of(PrimitiveKind::HeadX))];
  const double b = degree * values[static_cast<size_t>(layout.of(PrimitiveKind::HeadY))];
  const Eigen::Matrix3d r =
    (Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
  const Eigen::Vector3d neck = face.rig.neckPivot.cast<double>();
  for (Eigen::Index i = 0; i < count; ++i)
  {
    // Down the neck (Rig::neckFade) a vertex turns by w of each angle: R_w = R_y(w b) R_x(w a),
    // so d p/da = w R_w (e_x × q) and d p/db = w e_y × (p − n).
    const int vertex = points[static_cast<size_t>(i)];
    const double w = headTurnWeight(face.rig.neckFade, face.mesh.restPositions().col(vertex));
    const Eigen::Matrix3d rw =
      w == 1.0
        ? r
        : (Eigen::AngleAxisd(w * b, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(w * a, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const Eigen::Vector3d q = p.col(i) - neck;
    for (size_t k = 0; k < 3; ++k)
    {
      d[k].col(i) = rw * d[k].col(i);
    }
    p.col(i) = neck + rw * q;
    d[3].col(i) = w * degree * (rw * Eigen::Vector3d::UnitX().cross(q));
    d[4].col(i) = w * degree * Eigen::Vector3d::UnitY().cross(p.col(i) - neck);
  }
  if (posed != nullptr)
  {
    *posed = std::move(p);
  }
  return d;
}

} // namespace mien::model
