#include "model/generator/HeadLandmarks.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace mien::model::detail
{

namespace
{

// The vertices on the mesh's open boundary (edges with one triangle): the eye openings' rims and
// the lips along the mouth seam.
std::vector<char> boundaryVertices(const TriangleMesh& mesh)
{
  std::map<std::pair<int, int>, int> edges;
  const Eigen::Matrix3Xi& t = mesh.triangles();
  for (Eigen::Index i = 0; i < t.cols(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t(k, i), b = t((k + 1) % 3, i);
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<char> on(static_cast<size_t>(mesh.vertexCount()), 0);
  for (const auto& [edge, count] : edges)
  {
    if (count == 1)
    {
      on[static_cast<size_t>(edge.first)] = on[static_cast<size_t>(edge.second)] = 1;
    }
  }
  return on;
}

} // namespace

void placeLandmarks(const HeadBuilder& h, const HeadParameters& p, const std::vector<int>& lowerLipVertices,
                    int skinVertices, Face& face)
{
  const float k = p.size;
  const Eigen::Matrix3Xf& x = face.mesh.restPositions();
  const int n = std::min(skinVertices, face.mesh.vertexCount());
  const std::set<int> lowerLip(lowerLipVertices.begin(), lowerLipVertices.end());
  const std::vector<char> rim = boundaryVertices(face.mesh);
  // The best vertex by `score` among those `keep` accepts (the face's front half only: z > 0).
  const auto best = [&](const std::function<bool(const Eigen::Vector3f&, int)>& keep,
                        const std::function<float(const Eigen::Vector3f&)>& score) {
    int found = -1;
    float top = -std::numeric_limits<float>::infinity();
    for (int v = 0; v < n; ++v)
    {
      const Eigen::Vector3f q = x.col(v) / k; // in the shape's millimetres at size 1
      if (keep(q, v))
      {
        const float s = score(q);
        if (s > top)
        {
          top = s;
          found = v;
        }
      }
    }
    return found;
  };
  const auto nearest = [&](const Eigen::Vector3f& target,
                           const std::function<bool(const Eigen::Vector3f&, int)>& keep) {
    return best(keep, [&](const Eigen::Vector3f& q) { return -(q - target).squaredNorm(); });
  };
  const auto front = [](const Eigen::Vector3f& q, int) { return q.z() > 0.0f; };
  const auto onMidline = [](float yLo, float yHi) {
    return [=](const Eigen::Vector3f& q, int) {
      return std::fabs(q.x()) < 2.0f && q.y() >= yLo && q.y() <= yHi && q.z() > 0;
    };
  };
  const auto forward = [](const Eigen::Vector3f& q) { return q.z(); };
  const auto backward = [](const Eigen::Vector3f& q) { return -q.z(); };
  const auto set = [&](const char* name, int vertex) {
    if (vertex >= 0)
    {
      face.landmarks.set({name, vertex, Eigen::Vector3f::Zero()});
    }
  };
  // A placed landmark's height; NaN for one not found (a coarse head may have no vertex where it
  // is looked for), which then matches no vertex, so the landmarks placed from it are left out
  // too instead of read through a null pointer (found by fuzz/seeds.cpp's 2000-triangle head).
  const auto y = [&](const char* name) {
    const Landmark* landmark = face.landmarks.find(name);
    return landmark == nullptr ? std::numeric_limits<float>::quiet_NaN() : x(1, landmark->vertex) / k;
  };

  // The profile down the midline.
  const float mouth = h.mouthY_;
  set("crown", best([](const Eigen::Vector3f&, int) { return true; }, [](const Eigen::Vector3f& q) { return q.y(); }));
  set("nose_tip", best(onMidline(mouth + 10.0f, -5.0f), forward));
  set("nasion", best(onMidline(-8.0f, 20.0f), backward));
  set("glabella", best(onMidline(y("nasion") + 4.0f, y("nasion") + 30.0f), forward));
  const float foreheadY = y("glabella") + 38.0f;
  set("forehead", best(onMidline(foreheadY - 10.0f, foreheadY + 10.0f),
                       [&](const Eigen::Vector3f& q) { return -std::fabs(q.y() - foreheadY); }));
  const auto seam = [&](bool lower) {
    return [=, &lowerLip, &rim](const Eigen::Vector3f& q, int v) {
      return rim[static_cast<size_t>(v)] && std::fabs(q.y() - mouth) < 0.5f && q.z() > 0 &&
             (lowerLip.count(v) > 0) == lower;
    };
  };
  set("upper_lip_inner", best(seam(false), [](const Eigen::Vector3f& q) { return -std::fabs(q.x()); }));
  set("lower_lip_inner", best(seam(true), [](const Eigen::Vector3f& q) { return -std::fabs(q.x()); }));
  set("upper_lip_outer", best(onMidline(mouth + 1.0f, mouth + 10.0f), forward));
  set("lower_lip_outer", best(onMidline(mouth - 12.0f, mouth - 1.0f), forward));
  set("subnasale", best(onMidline(y("upper_lip_outer") + 2.0f, y("nose_tip") - 2.0f), backward));
  set("chin", best(onMidline(h.chinY_, mouth - 20.0f), forward));
  // The lowest point of the chin's curve: the first midline vertex below the pogonion whose normal
  // points more down than forward, as ICT-FaceKit's and MediaPipe's files place it. (The midline
  // vertex lowest and most forward, as it was, lay at the turn into the throat, 43 mm behind the
  // chin: carried to ICT's true menton, the jaw's tag faded over its chin, which folded at Jaw open.)
  const Eigen::Matrix3Xf& normals = face.mesh.restNormals();
  const auto midlineBelowChin = onMidline(h.chinY_ - 25.0f, y("chin") - 0.5f);
  set("menton",
      best([&](const Eigen::Vector3f& q, int v) { return midlineBelowChin(q, v) && -normals(1, v) > normals(2, v); },
           [](const Eigen::Vector3f& q) { return q.y(); }));
  set("neck", best(onMidline(h.chinY_ - 60.0f, h.chinY_ - 35.0f),
                   [&](const Eigen::Vector3f& q) { return -std::fabs(q.y() - (h.chinY_ - 45.0f)); }));

  for (const float side : {1.0f, -1.0f})
  {
    const std::string s = side > 0 ? "left_" : "right_";
    const auto name = [&](const char* what) { return s + what; };
    const auto named = [&](const std::string& what, int vertex) {
      if (vertex >= 0)
      {
        face.landmarks.set({what, vertex, Eigen::Vector3f::Zero()});
      }
    };
    const float ex = side * h.eyeX_;
    // The eye opening's rim: its corners are its ends along x, its lid midpoints its top and
    // bottom above and below the eye centre.
    const auto eyeRim = [&, ex](const Eigen::Vector3f& q, int v) {
      return rim[static_cast<size_t>(v)] && std::fabs(q.x() - ex) < 2.0f * h.eyeHalfWidth_ &&
             std::fabs(q.y()) < 15.0f && q.z() > 0;
    };
    named(name("eye_inner"), best(eyeRim, [&](const Eigen::Vector3f& q) { return -side * q.x(); }));
    named(name("eye_outer"), best(eyeRim, [&](const Eigen::Vector3f& q) { return side * q.x(); }));
    const auto aboveCentre = [&, ex](const Eigen::Vector3f& q) { return -std::fabs(q.x() - ex) * 0.3f; };
    named(name("upper_lid"), best([&](const Eigen::Vector3f& q, int v) { return eyeRim(q, v) && q.y() > 0.5f; },
                                  [&](const Eigen::Vector3f& q) { return q.y() + aboveCentre(q); }));
    named(name("lower_lid"), best([&](const Eigen::Vector3f& q, int v) { return eyeRim(q, v) && q.y() < -0.5f; },
                                  [&](const Eigen::Vector3f& q) { return -q.y() + aboveCentre(q); }));
    // The brow along its ridge, above the eye: points of the shape, snapped to the skin.
    const float browY = h.eyeUp_ + 14.0f;
    const auto browAt = [&](float dx, float dy) {
      const float bx = ex + side * dx;
      return nearest({bx, browY + dy, h.skinZ(bx, browY + dy)}, front);
    };
    named(name("brow_inner"), browAt(-0.85f * h.eyeHalfWidth_, -1.0f));
    named(name("brow_middle"), browAt(0.0f, 3.0f));
    named(name("brow_outer"), browAt(1.1f * h.eyeHalfWidth_, -1.0f));
    // The nose's wing: the widest point of the nose a little above the subnasale.
    const float alaY = y("subnasale") + 5.0f;
    named(name("ala"), best(
                         [&](const Eigen::Vector3f& q, int) {
                           return side * q.x() > 0 && side * q.x() < 28.0f * p.noseWidth &&
                                  std::fabs(q.y() - alaY) < 3.0f && q.z() > h.skinZ(side * 30.0f, alaY);
                         },
                         [&](const Eigen::Vector3f& q) {
                           // Out along the wing, but still on the nose (in front of the cheek behind it).
                           return side * q.x() + 0.5f * (q.z() - h.skinZ(q.x(), q.y()));
                         }));
    named(name("mouth_corner"), best(
                                  [&](const Eigen::Vector3f& q, int v) {
                                    return rim[static_cast<size_t>(v)] && std::fabs(q.y() - mouth) < 0.5f &&
                                           q.z() > 0 && side * q.x() > 0;
                                  },
                                  [&](const Eigen::Vector3f& q) { return side * q.x(); }));
    const float cx = ex + side * 0.45f * h.eyeHalfWidth_;
    named(name("cheekbone"), nearest({cx, -22.0f, h.skinZ(cx, -22.0f)}, front));
    // The jaw's angle and the ear's tragion are on the side of the head, from the base shape.
    named(name("jaw_angle"), nearest(h.surface(mouth - 22.0f, side * 1.25f), front));
    named(name("ear"),
          nearest(h.surface(-12.0f, side * (pi / 2 + 0.12f)), [](const Eigen::Vector3f&, int) { return true; }));
  }
}

} // namespace mien::model::detail
