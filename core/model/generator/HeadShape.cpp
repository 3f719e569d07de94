// The head's shape: cross-sections, the base surface and the feature offsets (see HeadShape.h).
#include "model/generator/HeadShape.h"

namespace mien::model::detail
{
namespace
{

Section sectionAt(float y)
{
  if (y >= sections.front().y)
  {
    return sections.front();
  }
  if (y <= sections.back().y)
  {
    return sections.back();
  }
  size_t i = 0;
  while (!(y <= sections[i].y && y >= sections[i + 1].y))
  {
    ++i;
  }
  const Section& a = sections[i];
  const Section& b = sections[i + 1];
  const Section& a0 = sections[i == 0 ? 0 : i - 1];
  const Section& b1 = sections[std::min(sections.size() - 1, i + 2)];
  const float t = (a.y - y) / (a.y - b.y);
  const auto cr = [t](float p0, float p1, float p2, float p3) {
    return 0.5f * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
                   (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
  };
  return {y, cr(a0.halfWidth, a.halfWidth, b.halfWidth, b1.halfWidth), cr(a0.front, a.front, b.front, b1.front),
          cr(a0.back, a.back, b.back, b1.back)};
}

float signedPow(float v, float e)
{
  return std::copysign(std::pow(std::fabs(v), e), v);
}

} // namespace

HeadBuilder::HeadBuilder(const HeadParameters& p)
  : p_(p)
{
  eyeX_ = 32.0f * p.eyeSpacing;
  eyeRadius_ = 12.0f * p.eyeSize;
  eyeHalfWidth_ = 14.0f * p.eyeSize;
  eyeUp_ = 5.0f * p.eyeSize;
  eyeDown_ = 4.5f * p.eyeSize;
  mouthY_ = -70.0f;
  mouthHalfWidth_ = 25.0f * std::sqrt(p.jawWidth);
  chinY_ = -70.0f - 44.0f * p.chinLength;
  const float a = p.age;
  const float b = p.build;
  const float m = p.masculinity;
  const auto positive = [](float v) { return std::max(0.0f, v); };
  browRidge_ = 5.0f * (1.0f + 0.45f * m) * (1.0f + 0.1f * a);
  glabella_ = 2.0f * (1.0f + 0.6f * m);
  socketDepth_ = 11.0f * p.eyeSize * (1.0f + 0.12f * a);
  cheekbone_ = 6.0f * (1.0f - 0.2f * b);
  cheekFat_ = 3.0f * (1.0f + 0.6f * b - 0.25f * a);
  jowl_ = 2.5f * positive(a) + 1.5f * positive(b);
  underChin_ = 6.0f * positive(b) + 3.0f * positive(a);
  neckWidth_ = 1.0f + 0.06f * m + 0.08f * b;
  adamsApple_ = 2.2f * (1.0f + 0.9f * m);
  earLength_ = 1.0f + 0.07f * a;
  nasolabial_ = 1.4f * positive(a);
}

Eigen::Vector3f HeadBuilder::base(float y, float theta) const
{
  float scale = 1.0f;
  float sy = y;
  if (y > sections.front().y)
  {
    // Crown: a dome whose sections shrink as a quarter ellipse up to y = 114.
    const float t = std::min(1.0f, (y - sections.front().y) / 74.0f);
    scale = std::sqrt(std::max(0.0f, 1.0f - t * t));
    sy = sections.front().y;
  }
  Section s = sectionAt(sy);
  const float widthFactor =
    y < -20 ? (1.0f + (p_.jawWidth - 1.0f) * smoothstep(-20, -90, y)) * p_.faceWidth : p_.faceWidth;
  // Above y = 40 the face's width fades out over the crown's dome (continuous at y = 40).
  const float crownWidth = 1.0f + (p_.faceWidth - 1.0f) * (1.0f - smoothstep(0.0f, 1.0f, (y - 40.0f) / 74.0f));
  // The neck and shoulders, wider or narrower with the build and the masculinity, from below the jaw.
  const float neckFactor = 1.0f + (neckWidth_ - 1.0f) * smoothstep(-95.0f, -125.0f, y);
  const float hw = s.halfWidth * scale * (y < 40 ? widthFactor : crownWidth) * neckFactor;
  const float c = std::cos(theta);
  const float sn = std::sin(theta);
  // Superellipse: the front a little flatter than an ellipse.
  const float e = c > 0 ? 0.86f : 0.92f;
  const float x = hw * signedPow(sn, e);
  float z = (c > 0 ? s.front : s.back) * scale * signedPow(c, e) * neckFactor;
  if (c > 0 && underChin_ > 0.0f)
  {
    // The fat under the chin (a heavier or older face): it fills the angle between chin and throat.
    z += underChin_ * c * c * gauss(0.0f, 1.0f, y + 124.0f, 8.0f);
  }
  const float neck = neckOffset(y, theta, adamsApple_);
  if (neck > 0.0f)
  {
    const float r = std::max(1e-3f, std::hypot(x, z));
    return {x + neck * x / r, y, z + neck * z / r};
  }
  return {x, y, z};
}

float HeadBuilder::feature(float x, float y, float z) const
{
  if (z <= 0)
  {
    return 0;
  }
  const float ax = std::fabs(x);
  const float front = smoothstep(10.0f, 45.0f, z);
  float d = 0;
  // Brow ridge and forehead.
  d += browRidge_ * gauss(ax - 28.0f, 22.0f, y - 16.0f, 7.0f);
  d += glabella_ * gauss(x, 14.0f, y - 14.0f, 8.0f);
  // Eye sockets.
  d -= socketDepth_ * gauss(ax - eyeX_, 17.0f, y - 0.5f, 11.0f);
  // Cheekbones and cheeks; the jowls (an older or heavier face) beside the chin, over the jaw's line.
  d += cheekbone_ * gauss(ax - 47.0f * p_.faceWidth, 15.0f, y + 20.0f, 12.0f);
  d += cheekFat_ * gauss(ax - 35.0f, 14.0f, y + 42.0f, 14.0f);
  d += jowl_ * gauss(ax - 38.0f, 9.0f, y + 84.0f, 8.0f);
  if (nasolabial_ > 0.0f)
  {
    // The nasolabial fold of an older face: a groove from above the nose's wing down and out to
    // beside the mouth's corner, with the cheek a little full over it.
    const Eigen::Vector2f from(19.0f * p_.noseWidth, -50.0f * p_.noseLength + 9.0f);
    const Eigen::Vector2f to(mouthHalfWidth_ + 10.0f, mouthY_ - 10.0f);
    const Eigen::Vector2f q(ax, y);
    const Eigen::Vector2f line = to - from;
    const float along = std::clamp((q - from).dot(line) / line.squaredNorm(), 0.0f, 1.0f);
    // Signed distance across the line, positive on the cheek's side (out and up).
    const Eigen::Vector2f cheekSide = Eigen::Vector2f(-line.y(), line.x()).normalized();
    const float across = (q - from - along * line).dot(cheekSide);
    const float fade = std::sin(pi * along);
    d -= nasolabial_ * fade * gauss(across, 3.0f, 0.0f, 1.0f);
    d += 0.6f * nasolabial_ * fade * gauss(across - 5.0f, 3.5f, 0.0f, 1.0f);
  }
  // Nose: a ridge growing from the bridge to the tip, then the base.
  const float L = p_.noseLength;
  const float tipY = -38.0f * L;
  const float baseY = -50.0f * L;
  float ridge = 0;
  // Above y = 8 the bridge fades into the glabella (it used to stop there in a step, a seam across
  // the nose's root from eye to eye).
  if (y < 22.0f && y > baseY - 6.0f)
  {
    const float along = std::clamp((8.0f - y) / (8.0f - tipY), 0.0f, 1.2f);
    const float height =
      (5.0f + 17.0f * along * along) * L * smoothstep(baseY - 6.0f, tipY + 2.0f, y) * smoothstep(22.0f, 8.0f, y);
    const float width = (5.5f + 5.5f * along) * p_.noseWidth;
    ridge = height * gauss(x, width, 0.0f, 1.0f);
  }
  d += ridge;
  // The tip: two domes (the alar cartilages' domes) either side of the midline, so it is not a
  // blob.
  const float W = p_.noseWidth;
  d += 5.0f * L * gauss(x, 8.0f * W, y - tipY, 6.0f);
  d += 1.6f * L * gauss(ax - 3.2f * W, 2.8f * W, y - (tipY + 0.5f), 3.2f);
  // The wings (alae): round, set back from the tip, with the alar crease round them where they
  // meet the cheek, and the nostrils: hollows in the nose's underside between the wings and the
  // column (columella) in the middle.
  const float wingX = 13.5f * W;
  const float wingY = baseY + 5.0f;
  d += 7.0f * gauss(ax - wingX, 5.0f * W, y - wingY, 5.0f);
  d -= 2.2f * gauss(std::hypot((ax - wingX) / W, y - wingY) - 6.2f, 1.4f, 0.0f, 1.0f) *
       smoothstep(wingX - 2.0f * W, wingX + 1.0f * W, ax);
  d -= 3.0f * L * gauss(ax - 6.5f * W, 2.6f * W, y - (baseY + 3.0f), 2.0f);
  // Lips: the upper lip's red rises to the vermilion border in a cupid's bow (two peaks over the
  // philtrum's columns, a dip between), with the tubercle below the dip and a raised border (the
  // white roll); the lower lip is fuller, in two soft lobes; the corners turn in (the
  // commissures); above, the philtrum (a groove between two columns), below, the groove above
  // the chin, and the chin.
  const float F = p_.lipFullness;
  const float lipFade = smoothstep(mouthHalfWidth_ + 6.0f, mouthHalfWidth_ - 10.0f, ax);
  const float border = vermilionBorder(x);
  const float upperMiddle = 0.5f * (mouthY_ + border);
  const float upperHalf = std::max(1.5f, 0.5f * (border - mouthY_));
  d += 6.5f * F * lipFade * gauss(x, 30.0f, y - upperMiddle, upperHalf);
  d += 1.4f * F * gauss(x, 4.5f, y - (mouthY_ + 2.2f), 2.2f); // the tubercle
  d += 0.6f * lipFade * gauss(x, 60.0f, y - border, 1.5f);    // the white roll (no narrower than the grid)
  d += 8.0f * F * lipFade * gauss(x, 26.0f, y - (mouthY_ - 5.5f), 4.8f);
  d += 0.8f * F * lipFade * gauss(ax - 7.0f, 5.0f, y - (mouthY_ - 5.0f), 3.0f); // its lobes
  d -= 2.5f * gauss(x, 60.0f, y - mouthY_, 1.2f) * lipFade;                     // the line between the lips
  d -= 1.8f * gauss(ax - mouthHalfWidth_, 3.0f, y - mouthY_, 2.5f);             // the corners
  d += 2.5f * gauss(x, 16.0f, y - (mouthY_ + 13.0f), 6.0f);
  d -= 1.2f * gauss(x, 2.5f, y - (mouthY_ + 12.0f), 5.0f);         // philtrum groove
  d += 0.9f * gauss(ax - 5.0f, 1.8f, y - (mouthY_ + 13.0f), 5.0f); // its columns
  d -= 3.0f * gauss(x, 18.0f, y - (mouthY_ - 17.0f), 4.5f);
  d += 8.0f * gauss(x, 17.0f, y - (chinY_ + 12.0f), 10.0f);
  return d * front;
}

float HeadBuilder::vermilionBorder(float x) const
{
  const float ax = std::fabs(x);
  return mouthY_ + 8.0f * std::sqrt(p_.lipFullness) + 1.6f * gauss(ax - 5.5f, 3.5f, 0.0f, 1.0f) -
         1.0f * gauss(x, 2.2f, 0.0f, 1.0f) - 3.0f * smoothstep(8.0f, mouthHalfWidth_, ax);
}

Eigen::Vector3f HeadBuilder::surface(float y, float theta) const
{
  Eigen::Vector3f b = base(y, theta);
  b.z() += feature(b.x(), b.y(), b.z());
  return b;
}

float HeadBuilder::skinZ(float x, float y) const
{
  float lo = 0.0f;
  float hi = pi / 2;
  const float target = std::fabs(x);
  for (int i = 0; i < 40; ++i)
  {
    const float mid = 0.5f * (lo + hi);
    (base(y, mid).x() < target ? lo : hi) = mid;
  }
  return surface(y, std::copysign(0.5f * (lo + hi), x)).z();
}

} // namespace mien::model::detail
