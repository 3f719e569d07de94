// The bounded Levenberg–Marquardt fit of primitive values to a target (see ExpressionFit.h and
// docs/analysis.md).

#include "model/analysis/ExpressionFit.h"

#include "model/analysis/RigidDerivatives.h"

#include "model/pose/PoseEvaluator.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace mien::model
{
namespace
{

// Finite-difference step, as a share of a primitive's usual range: large enough to stand well
// above float rounding of the positions, small beside any kink of the kernels that matters.
constexpr double stepShare = 2e-3;
// A column this small (per unit of range, in head sizes) moves none of the points.
constexpr double unreachedNorm = 1e-7;
// Pairs whose columns are this close to parallel cannot be told apart.
constexpr double confusableCosine = 0.99;
constexpr double l1Epsilon = 1e-4; // of the range: where |z| is rounded off for the L1 weight

struct Problem
{
  const Face& face;
  PoseEvaluator evaluator;
  PosedFace posed;
  std::vector<int> points; // mesh vertices, in the target's order
  Eigen::Matrix3Xd target;
  std::vector<double> scale; // per point: √(wᵢ / M) / s
  int evaluations = 0;

  explicit Problem(const Face& f)
    : face(f)
    , evaluator(f)
  {
  }

  // The weighted residual r(x): 3 per point, scaled so that |r|² is the cost's first term.
  Eigen::VectorXd residual(const PrimitiveValues& values)
  {
    evaluator.evaluate(values, posed);
    ++evaluations;
    Eigen::VectorXd r(3 * static_cast<Eigen::Index>(points.size()));
    for (size_t i = 0; i < points.size(); ++i)
    {
      const Eigen::Vector3d d =
        posed.positions.col(points[i]).cast<double>() - target.col(static_cast<Eigen::Index>(i));
      r.segment<3>(3 * static_cast<Eigen::Index>(i)) = scale[i] * d;
    }
    return r;
  }

  // The residual's derivatives by the rigid primitives (RigidDerivatives.h), in rigidKinds'
  // order: one pose, with them at zero, instead of one a primitive.
  std::vector<Eigen::VectorXd> rigidColumns(const PrimitiveValues& values)
  {
    evaluator.evaluate(musclesOnly(face, values), posed);
    ++evaluations;
    const std::vector<Eigen::Matrix3Xd> d = rigidDerivatives(face, values, posed.positions, points);
    std::vector<Eigen::VectorXd> columns;
    for (const Eigen::Matrix3Xd& m : d)
    {
      Eigen::VectorXd column(3 * static_cast<Eigen::Index>(points.size()));
      for (size_t i = 0; i < points.size(); ++i)
      {
        column.segment<3>(3 * static_cast<Eigen::Index>(i)) = scale[i] * m.col(static_cast<Eigen::Index>(i));
      }
      columns.push_back(std::move(column));
    }
    return columns;
  }
};

struct Variables
{
  std::vector<int> index; // into the primitive values
  Eigen::VectorXd lo, hi, range, neutral;
};

// The regularisers' share of the cost, and their gradient and (IRLS) Hessian diagonal, halved
// as the normal equations take them.
struct Regulariser
{
  double alpha;
  double beta;
  const Variables& v;
  double gamma = 0;                          // the pull towards the previous frame's values
  const PrimitiveValues* previous = nullptr; // null: no previous frame

  double cost(const PrimitiveValues& x) const
  {
    double c = 0;
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(v.index.size()); ++j)
    {
      const double z = (x[static_cast<size_t>(v.index[static_cast<size_t>(j)])] - v.neutral[j]) / v.range[j];
      c += alpha * z * z + beta * std::fabs(z);
      if (previous != nullptr)
      {
        const auto at = static_cast<size_t>(v.index[static_cast<size_t>(j)]);
        const double y = (x[at] - (*previous)[at]) / v.range[j];
        c += gamma * y * y;
      }
    }
    return c;
  }
  void addTo(const PrimitiveValues& x, Eigen::VectorXd& g, Eigen::MatrixXd& h) const
  {
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(v.index.size()); ++j)
    {
      const double z = (x[static_cast<size_t>(v.index[static_cast<size_t>(j)])] - v.neutral[j]) / v.range[j];
      const double r = v.range[j];
      g[j] += alpha * z / r + 0.5 * beta * z / (r * (std::fabs(z) + l1Epsilon));
      h(j, j) += alpha / (r * r) + 0.5 * beta / (r * r * (std::fabs(z) + l1Epsilon));
      if (previous != nullptr)
      {
        const auto at = static_cast<size_t>(v.index[static_cast<size_t>(j)]);
        g[j] += gamma * (x[at] - (*previous)[at]) / (r * r);
        h(j, j) += gamma / (r * r);
      }
    }
  }
};

void checkTarget(const Face& face, const FitTarget& target, const FitOptions& options)
{
  const int n = face.mesh.vertexCount();
  const auto count = static_cast<Eigen::Index>(target.vertices.empty() ? n : target.vertices.size());
  if (target.positions.cols() != count)
  {
    throw std::invalid_argument(target.vertices.empty()
                                  ? "the target has " + std::to_string(target.positions.cols()) +
                                      " vertices; the face has " + std::to_string(n) +
                                      " (a posed copy of the same mesh is needed: same vertices in the same order)"
                                  : "the target has " + std::to_string(target.positions.cols()) + " points for " +
                                      std::to_string(target.vertices.size()) + " vertices");
  }
  for (const int v : target.vertices)
  {
    if (v < 0 || v >= n)
    {
      throw std::invalid_argument("target vertex " + std::to_string(v) + " is not one of the face's 0.." +
                                  std::to_string(n - 1));
    }
  }
  for (Eigen::Index i = 0; i < target.positions.cols(); ++i)
  {
    if (!target.positions.col(i).allFinite())
    {
      throw std::invalid_argument("target point " + std::to_string(i) + " has a coordinate that is not a number");
    }
  }
  if (!options.weights.empty())
  {
    if (static_cast<Eigen::Index>(options.weights.size()) != count)
    {
      throw std::invalid_argument("there are " + std::to_string(options.weights.size()) + " weights for " +
                                  std::to_string(count) + " target points");
    }
    if (std::any_of(options.weights.begin(), options.weights.end(),
                    [](float w) { return !(w >= 0.0f) || !std::isfinite(w); }))
    {
      throw std::invalid_argument("a weight is negative or not a number");
    }
    if (std::none_of(options.weights.begin(), options.weights.end(), [](float w) { return w > 0.0f; }))
    {
      throw std::invalid_argument("the mask is empty: no target point has a weight");
    }
  }
}

Variables freeVariables(const PrimitiveSet& primitives, const FitOptions& options)
{
  std::vector<int> chosen;
  if (options.free.empty())
  {
    for (int i = 0; i < primitives.size(); ++i)
    {
      chosen.push_back(i);
    }
  }
  for (const std::string& name : options.free)
  {
    const std::optional<int> i = primitives.find(name);
    if (!i)
    {
      throw std::invalid_argument("no primitive named \"" + name + "\" to fit");
    }
    chosen.push_back(*i);
  }
  for (const auto& [name, bound] : options.bounds)
  {
    if (!primitives.find(name))
    {
      throw std::invalid_argument("bounds for \"" + name + "\", which is not a primitive");
    }
    if (!(bound.first <= bound.second))
    {
      throw std::invalid_argument("the bounds of \"" + name + "\" are not low ≤ high");
    }
  }
  Variables v;
  v.index = chosen;
  const auto n = static_cast<Eigen::Index>(chosen.size());
  v.lo.resize(n);
  v.hi.resize(n);
  v.range.resize(n);
  v.neutral.resize(n);
  for (Eigen::Index j = 0; j < n; ++j)
  {
    const PrimitiveInfo& info = primitives[chosen[static_cast<size_t>(j)]];
    const auto bound = options.bounds.find(info.name);
    v.lo[j] = bound != options.bounds.end() ? bound->second.first : info.usualMin;
    v.hi[j] = bound != options.bounds.end() ? bound->second.second : info.usualMax;
    const double usual = static_cast<double>(info.usualMax) - info.usualMin;
    v.range[j] = usual > 0 ? usual : 1.0;
    v.neutral[j] = info.defaultValue;
  }
  return v;
}

float headSize(const Face& face)
{
  const Eigen::Matrix3Xf& rest = face.mesh.restPositions();
  if (rest.cols() == 0)
  {
    return 1.0f;
  }
  const float size = (rest.rowwise().maxCoeff() - rest.rowwise().minCoeff()).norm();
  return size > 0 ? size : 1.0f;
}

// What one frame of a sequence hands the next: its values (the next frame starts there and is
// pulled towards them) and its Jacobian, reused as long as it leads downhill (a chord method:
// frames a thirtieth of a second apart differ little, and a Jacobian costs a pose per primitive).
struct Carry
{
  bool valid = false;
  PrimitiveValues previous;
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd gaussNewton;
  std::vector<bool> reached;
  double smoothness = 0;
};

FitResult fitOne(Problem& problem, const PrimitiveSet& primitives, const Variables& v, const FitTarget& target,
                 const FitOptions& options, Carry* carry)
{
  const Face& face = problem.face;
  FitResult result;
  result.size = headSize(face);

  // The points, their weights and the residual's scale.
  problem.points.clear();
  problem.scale.clear();
  const auto count = target.positions.cols();
  double weightSum = 0;
  for (Eigen::Index i = 0; i < count; ++i)
  {
    const double w = options.weights.empty() ? 1.0 : options.weights[static_cast<size_t>(i)];
    if (w > 0)
    {
      problem.points.push_back(target.vertices.empty() ? static_cast<int>(i) : target.vertices[static_cast<size_t>(i)]);
      problem.scale.push_back(w);
      weightSum += w;
    }
  }
  problem.target.resize(3, static_cast<Eigen::Index>(problem.points.size()));
  for (Eigen::Index i = 0, k = 0; i < count; ++i)
  {
    if (options.weights.empty() || options.weights[static_cast<size_t>(i)] > 0)
    {
      problem.target.col(k++) = target.positions.col(i).cast<double>();
    }
  }
  for (double& s : problem.scale)
  {
    s = std::sqrt(s / weightSum) / result.size;
  }

  // The start, inside the bounds.
  PrimitiveValues x = primitives.defaults();
  if (!options.start.empty())
  {
    if (options.start.size() != x.size())
    {
      throw std::invalid_argument("the start has " + std::to_string(options.start.size()) + " values; the rig has " +
                                  std::to_string(x.size()) + " primitives");
    }
    x = options.start;
  }
  const auto clampInto = [&](PrimitiveValues& values) {
    for (size_t j = 0; j < v.index.size(); ++j)
    {
      float& value = values[static_cast<size_t>(v.index[j])];
      value = static_cast<float>(
        std::clamp<double>(value, v.lo[static_cast<Eigen::Index>(j)], v.hi[static_cast<Eigen::Index>(j)]));
    }
  };
  clampInto(x);
  // An eye's pitch moves the skin only through its lid's follow of the gaze (Rig::lidsFollowGaze),
  // exactly as the lid's own primitive does: the skin cannot tell the two apart, so the pitch is
  // held at its default and reported unreached, as on a face whose lids keep still.
  const auto heldGaze = [&](size_t j) {
    const PrimitiveKind kind = primitives[v.index[j]].kind;
    return face.rig.lidsFollowGaze != 0.0f && (kind == PrimitiveKind::LeftEyeX || kind == PrimitiveKind::RightEyeX);
  };
  for (size_t j = 0; j < v.index.size(); ++j)
  {
    if (heldGaze(j))
    {
      const auto e = static_cast<Eigen::Index>(j);
      x[static_cast<size_t>(v.index[j])] = static_cast<float>(std::clamp(v.neutral[e], v.lo[e], v.hi[e]));
    }
  }

  const PrimitiveValues neutralValues = primitives.defaults();
  const Eigen::VectorXd rest = problem.residual(neutralValues);
  Eigen::VectorXd r = problem.residual(x);
  // The weights are relative to the target's own displacement (its cost at rest), so that they
  // mean the same for a wide smile and a slight twitch, on a head of any size and density.
  const double displacement = std::max(rest.squaredNorm(), 1e-12);
  Regulariser regulariser{options.neutralWeight * displacement, options.l1Weight * displacement, v};
  const bool chord = carry != nullptr && carry->valid;
  if (chord)
  {
    regulariser.gamma = carry->smoothness * displacement;
    regulariser.previous = &carry->previous;
  }
  double cost = r.squaredNorm() + regulariser.cost(x);
  double lambda = 1e-3;
  Eigen::MatrixXd jacobian;
  Eigen::MatrixXd gaussNewton; // JᵀJ of the Jacobian in hand
  std::vector<bool> reached(v.index.size(), true);
  for (size_t j = 0; j < v.index.size(); ++j)
  {
    reached[j] = !heldGaze(j);
  }
  bool needFresh = !chord; // a Jacobian of this frame is needed before the first step
  if (chord)
  {
    jacobian = std::move(carry->jacobian);
    gaussNewton = std::move(carry->gaussNewton);
    reached = carry->reached;
    needFresh = jacobian.rows() != r.size(); // another set of points: the old one does not apply
  }
  const bool findUnreached = !chord;
  // Which free values are rigid primitives: their index in rigidKinds, or -1.
  std::vector<int> rigidAt(v.index.size(), -1);
  {
    const PrimitiveLayout layout(face.rig);
    for (size_t j = 0; j < v.index.size(); ++j)
    {
      for (size_t k = 0; k < std::size(rigidKinds); ++k)
      {
        if (v.index[j] == layout.of(rigidKinds[k]))
        {
          rigidAt[j] = static_cast<int>(k);
        }
      }
    }
  }

  for (int iteration = 0; iteration < options.maxIterations; ++iteration)
  {
    // The Jacobian, one forward difference per free primitive, stepping into the bounds: every
    // iteration for one fit; in a sequence, only when the one in hand stops leading downhill.
    const auto n = static_cast<Eigen::Index>(v.index.size());
    const bool fresh = carry == nullptr || needFresh;
    needFresh = false;
    // The rigid primitives' columns analytically (RigidDerivatives.h), the muscles' by differences.
    std::vector<Eigen::VectorXd> rigid;
    if (fresh && std::any_of(rigidAt.begin(), rigidAt.end(), [](int k) { return k >= 0; }))
    {
      rigid = problem.rigidColumns(x);
    }
    for (Eigen::Index j = 0; fresh && j < n; ++j)
    {
      if (j == 0)
      {
        jacobian.resize(r.size(), n);
      }
      if (!reached[static_cast<size_t>(j)])
      {
        jacobian.col(j).setZero();
        continue;
      }
      const auto at = static_cast<size_t>(v.index[static_cast<size_t>(j)]);
      if (const int k = rigidAt[static_cast<size_t>(j)]; k >= 0)
      {
        jacobian.col(j) = rigid[static_cast<size_t>(k)];
      }
      else
      {
        PrimitiveValues stepped = x;
        double h = stepShare * v.range[j];
        if (x[at] + h > v.hi[j])
        {
          h = -h;
        }
        stepped[at] = static_cast<float>(x[at] + h);
        h = static_cast<double>(stepped[at]) - x[at]; // the step float can hold
        jacobian.col(j) = (problem.residual(stepped) - r) / h;
      }
      if (findUnreached && iteration == 0 && jacobian.col(j).norm() * v.range[j] < unreachedNorm)
      {
        reached[static_cast<size_t>(j)] = false; // left at its default
        x[at] = static_cast<float>(std::clamp(v.neutral[j], v.lo[j], v.hi[j]));
        jacobian.col(j).setZero();
      }
    }
    if (findUnreached && iteration == 0)
    {
      r = problem.residual(x);
      cost = r.squaredNorm() + regulariser.cost(x);
    }
    Eigen::VectorXd g = jacobian.transpose() * r;
    if (fresh || gaussNewton.rows() != n)
    {
      gaussNewton = jacobian.transpose() * jacobian; // the costly product: once per Jacobian
    }
    Eigen::MatrixXd h = gaussNewton;
    regulariser.addTo(x, g, h);

    // The active set: a value at a bound that the gradient pushes further out stays there.
    std::vector<Eigen::Index> moving;
    for (Eigen::Index j = 0; j < n; ++j)
    {
      const double value = x[static_cast<size_t>(v.index[static_cast<size_t>(j)])];
      const bool atLow = value <= v.lo[j] && g[j] > 0;
      const bool atHigh = value >= v.hi[j] && g[j] < 0;
      if (reached[static_cast<size_t>(j)] && !atLow && !atHigh)
      {
        moving.push_back(j);
      }
    }
    const auto m = static_cast<Eigen::Index>(moving.size());
    if (m == 0)
    {
      result.converged = true;
      break;
    }
    Eigen::MatrixXd hm(m, m);
    Eigen::VectorXd gm(m);
    for (Eigen::Index a = 0; a < m; ++a)
    {
      gm[a] = g[moving[static_cast<size_t>(a)]];
      for (Eigen::Index b = 0; b < m; ++b)
      {
        hm(a, b) = h(moving[static_cast<size_t>(a)], moving[static_cast<size_t>(b)]);
      }
    }

    // Levenberg–Marquardt: damp until a step lowers the cost.
    bool improved = false;
    double newCost = cost;
    PrimitiveValues candidate;
    Eigen::VectorXd candidateResidual;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt)
    {
      Eigen::MatrixXd damped = hm;
      for (Eigen::Index a = 0; a < m; ++a)
      {
        damped(a, a) += lambda * std::max(hm(a, a), 1e-12);
      }
      const Eigen::VectorXd step = damped.ldlt().solve(-gm);
      candidate = x;
      for (Eigen::Index a = 0; a < m; ++a)
      {
        const auto at = static_cast<size_t>(v.index[static_cast<size_t>(moving[static_cast<size_t>(a)])]);
        candidate[at] = static_cast<float>(candidate[at] + step[a]);
      }
      clampInto(candidate);
      candidateResidual = problem.residual(candidate);
      newCost = candidateResidual.squaredNorm() + regulariser.cost(candidate);
      if (newCost < cost)
      {
        improved = true;
        lambda = std::max(lambda / 3.0, 1e-9);
      }
      else
      {
        lambda *= 4.0;
      }
    }
    result.iterations = iteration + 1;
    if (!improved && !fresh)
    {
      needFresh = true; // the Jacobian in hand is stale: work out this frame's and try again
      lambda = 1e-3;
      continue;
    }
    if (!improved)
    {
      result.converged = true; // no step lowers the cost: a minimum (within the bounds)
      break;
    }
    const double gain = cost - newCost;
    x = candidate;
    r = candidateResidual;
    cost = newCost;
    if (options.progress && !options.progress(iteration, cost))
    {
      result.cancelled = true;
      break;
    }
    // Done when a step gains next to nothing, or the fit leaves less than a hundred-thousandth of
    // the target's displacement (rms) unexplained: further steps only polish float rounding.
    if (gain <= 1e-6 * cost || cost <= 1e-10 * displacement)
    {
      result.converged = true;
      break;
    }
  }

  // What the fit explains, and where it does not.
  result.values = x;
  result.cost = cost;
  result.evaluations = problem.evaluations;
  const double weighted = r.squaredNorm();
  const double restWeighted = rest.squaredNorm();
  result.rms = static_cast<float>(std::sqrt(weighted) * result.size);
  result.targetRms = static_cast<float>(std::sqrt(restWeighted) * result.size);
  result.explained =
    restWeighted > 0 ? static_cast<float>(1.0 - weighted / restWeighted) : (weighted == 0 ? 1.0f : 0.0f);
  std::map<std::string, FitRegion> regions;
  std::vector<bool> rigid;
  for (const int i : v.index)
  {
    rigid.push_back(primitives[i].kind == PrimitiveKind::HeadX || primitives[i].kind == PrimitiveKind::HeadY);
  }
  const auto points = static_cast<Eigen::Index>(problem.points.size());
  for (Eigen::Index i = 0; i < points; ++i)
  {
    const double distance = r.segment<3>(3 * i).norm() / problem.scale[static_cast<size_t>(i)];
    result.max = std::max(result.max, static_cast<float>(distance));
    Eigen::Index strongest = -1;
    double most = 0;
    for (Eigen::Index j = 0; j < jacobian.cols(); ++j)
    {
      if (rigid[static_cast<size_t>(j)])
      {
        continue; // the head's turn moves every point: it says nothing of where a point lies
      }
      const double moved = jacobian.block<3, 1>(3 * i, j).squaredNorm() * v.range[j] * v.range[j];
      if (moved > most)
      {
        most = moved;
        strongest = j;
      }
    }
    const bool moves = strongest >= 0 && std::sqrt(most) / problem.scale[static_cast<size_t>(i)] > 1e-4 * result.size;
    FitRegion& region =
      regions[moves ? primitives[v.index[static_cast<size_t>(strongest)]].group : std::string("unmoved")];
    region.points += 1;
    region.rms += static_cast<float>(distance * distance);
    region.max = std::max(region.max, static_cast<float>(distance));
  }
  for (auto& [name, region] : regions)
  {
    region.name = name;
    region.rms = std::sqrt(region.rms / static_cast<float>(region.points));
    result.regions.push_back(region);
  }
  std::sort(result.regions.begin(), result.regions.end(),
            [](const FitRegion& a, const FitRegion& b) { return a.rms > b.rms; });

  // Primitives the points cannot tell apart (a frame of a sequence leaves this out: it would
  // cost more than the frame's fit).
  for (Eigen::Index a = 0; carry == nullptr && a < jacobian.cols(); ++a)
  {
    const double na = jacobian.col(a).norm();
    for (Eigen::Index b = a + 1; b < jacobian.cols() && na > 0; ++b)
    {
      const double nb = jacobian.col(b).norm();
      if (nb == 0)
      {
        continue;
      }
      const double similarity = std::fabs(jacobian.col(a).dot(jacobian.col(b))) / (na * nb);
      if (similarity > confusableCosine)
      {
        result.confusable.push_back({primitives[v.index[static_cast<size_t>(a)]].name,
                                     primitives[v.index[static_cast<size_t>(b)]].name, static_cast<float>(similarity)});
      }
    }
  }
  for (size_t j = 0; j < v.index.size(); ++j)
  {
    if (!reached[j])
    {
      result.unreached.push_back(primitives[v.index[j]].name);
    }
    // On a bound that is not its rest value: the shape asks for more than the bounds allow.
    const auto at = static_cast<Eigen::Index>(j);
    const double value = x[static_cast<size_t>(v.index[j])];
    const double restValue = primitives[v.index[j]].defaultValue;
    const double slack = 1e-6 * v.range[at];
    for (const double bound : {v.lo[at], v.hi[at]})
    {
      if (std::fabs(value - bound) <= slack && std::fabs(bound - restValue) > slack)
      {
        result.atBound.push_back(primitives[v.index[j]].name);
      }
    }
  }
  if (carry != nullptr)
  {
    carry->valid = true;
    carry->previous = x;
    carry->jacobian = std::move(jacobian);
    carry->gaussNewton = std::move(gaussNewton);
    carry->reached = reached;
  }
  return result;
}

} // namespace

FitResult fitExpression(const Face& face, const FitTarget& target, const FitOptions& options)
{
  checkTarget(face, target, options);
  const PrimitiveSet primitives(face.rig);
  const Variables v = freeVariables(primitives, options);
  Problem problem(face);
  return fitOne(problem, primitives, v, target, options, nullptr);
}

std::vector<FitResult> fitSequence(const Face& face, const std::vector<FitTarget>& frames, const FitOptions& options,
                                   float smoothness, const std::function<bool(int frame)>& progress)
{
  for (const FitTarget& frame : frames) // all checked before any is fitted
  {
    checkTarget(face, frame, options);
  }
  if (!(smoothness >= 0.0f) || !std::isfinite(smoothness))
  {
    throw std::invalid_argument("the smoothness weight must be a number ≥ 0");
  }
  const PrimitiveSet primitives(face.rig);
  const Variables v = freeVariables(primitives, options);
  Problem problem(face);
  Carry carry;
  carry.smoothness = smoothness;
  std::vector<FitResult> results;
  FitOptions frameOptions = options;
  for (size_t f = 0; f < frames.size(); ++f)
  {
    if (carry.valid)
    {
      frameOptions.start = carry.previous; // warm-started from the frame before
    }
    const int before = problem.evaluations;
    results.push_back(fitOne(problem, primitives, v, frames[f], frameOptions, &carry));
    results.back().evaluations = problem.evaluations - before;
    if (progress && !progress(static_cast<int>(f)))
    {
      results.back().cancelled = true;
      break;
    }
  }
  return results;
}

} // namespace mien::model
