#pragma once
// What of an Assimp scene the face mesh does not take as it is: an embedded texture (kept as its
// compressed bytes) and the animations (reported). Apart from AssimpImporter so that the tests can
// hand them scenes and textures of their own making.

#include "model/rig/Face.h"

#include <assimp/scene.h>

#include <optional>
#include <string>
#include <vector>

namespace mien::plugin
{

// An embedded texture's compressed bytes (Assimp keeps PNG and JPEG as stored: mHeight 0, mWidth
// bytes) into `image`, or why it cannot be the face's image (the reason reads after "the
// base-colour image"). Texels Assimp decoded itself (mHeight > 0, e.g. MD2 or some FBX) are not
// taken: the model keeps files as stored and decodes nothing.
std::optional<std::string> embeddedImageOf(const aiTexture* texture, model::EmbeddedImage& image);

// One warning per animation (the first 8; then how many more), each naming its length and
// channels: a Mien clip animates primitives, so morph-weight keys have no place in one.
void reportAnimations(const aiScene& scene, const std::string& name, std::vector<std::string>& warnings);

} // namespace mien::plugin
