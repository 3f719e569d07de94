#pragma once
// Internal to the head generator (a detail, not model API): the skin's finer tones, laid over the
// base colour HeadRig's colourSkin mixes (skin, flush, jaw, lips) before the brows and hair: the
// shade round the eyes (darker and cooler under them, pinker at the inner corners and on the upper
// lids), the nostrils' dark insides, a bluer shadow where a beard grows (off the upper lip), a
// warmer nose tip. Each a soft field in the face's own coordinates, so no edge shows. Then the
// folds of the finished skin shaded in (shadeFolds).

#include "model/generator/HeadShape.h"

#include "model/rig/Face.h"

#include <Eigen/Core>

#include <vector>

namespace mien::model::detail
{

// `u` is a rest position over the head's size (mm at size 1), `c` its colour so far.
Eigen::Vector3f toneSkin(const HeadBuilder& h, const Eigen::Vector3f& u, const Eigen::Vector3f& c);

// Per vertex, how sharply the rest surface is hollowed there (1/mm at size 1: about the mean
// curvature of a hollow, positive; negative on ridges and on the head's own convex shape),
// averaged over about `radius` mm so that the mesh's density matters little.
std::vector<float> restCavity(const TriangleMesh& mesh, float radius);

// The skin's creases as shade in its colours, a cheap stand-in for ambient occlusion: hollows of
// the rest surface (the line between the lips, the lids' creases and the eye corners, the
// nostrils, the alar crease, the folds round the chin) darker and a little warmer (light that
// reaches into a fold has bounced off skin). Not on the upper lip under the nose, where the
// nose's own shade is enough (twice, the fold reads as a moustache). `face.skinColours` is
// colourSkin's.
void shadeFolds(const HeadBuilder& h, Face& face);

} // namespace mien::model::detail
