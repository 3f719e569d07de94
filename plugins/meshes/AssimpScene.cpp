// See AssimpScene.h.

#include "meshes/AssimpScene.h"

#include "model/base/JsonText.h"
#include "model/base/Limits.h"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace mien::plugin
{

std::optional<std::string> embeddedImageOf(const aiTexture* texture, model::EmbeddedImage& image)
{
  if (texture == nullptr)
  {
    return "names an embedded image that the file does not hold";
  }
  if (texture->mHeight != 0)
  {
    return "is embedded as " + std::to_string(texture->mWidth) + " x " + std::to_string(texture->mHeight) +
           " uncompressed texels, which Mien does not take (only PNG or JPEG files as stored)";
  }
  if (texture->pcData == nullptr || texture->mWidth == 0)
  {
    return "is embedded but empty";
  }
  std::string bytes(reinterpret_cast<const char*>(texture->pcData), texture->mWidth);
  const model::ImageFormat format = model::imageFormatOf(bytes);
  if (format == model::ImageFormat::none)
  {
    std::string hint;
    for (const char c : std::string_view(texture->achFormatHint, strnlen(texture->achFormatHint, HINTMAXTEXTURELEN)))
    {
      hint += std::isalnum(static_cast<unsigned char>(c)) ? c : '?';
    }
    return "is embedded in a format other than PNG or JPEG" + (hint.empty() ? std::string() : " (\"" + hint + "\")");
  }
  image = {format, std::move(bytes)};
  return std::nullopt;
}

// The scene's animations, which the face does not keep: a Mien clip animates primitives (muscle
// contractions, jaw, lids, gaze), whose poses are no weighted sum of morph targets, so morph-weight
// keys have no place in one (see docs/ARCHITECTURE.md). They are named in the warnings, so a user
// knows what the file held; the targets themselves are kept and can be shown one by one.
void reportAnimations(const aiScene& scene, const std::string& name, std::vector<std::string>& warnings)
{
  constexpr unsigned listed = 8;
  for (unsigned a = 0; a < scene.mNumAnimations && a < listed; ++a)
  {
    const aiAnimation* animation = scene.mAnimations[a];
    if (animation == nullptr)
    {
      continue;
    }
    std::string title = animation->mName.C_Str();
    if (title.empty() || !model::isValidUtf8(title) || title.size() > model::limits::maxNameBytes)
    {
      title = "animation " + std::to_string(a);
    }
    size_t morphKeys = 0;
    for (unsigned c = 0; c < animation->mNumMorphMeshChannels; ++c)
    {
      morphKeys += animation->mMorphMeshChannels[c] != nullptr ? animation->mMorphMeshChannels[c]->mNumKeys : 0;
    }
    const double ticks = animation->mTicksPerSecond > 0 ? animation->mTicksPerSecond : 25.0; // Assimp's default
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.3g", animation->mDuration / ticks);
    std::string what = std::to_string(animation->mNumMorphMeshChannels) + " morph-weight channels (" +
                       std::to_string(morphKeys) + " keys)";
    if (animation->mNumChannels > 0)
    {
      what += ", " + std::to_string(animation->mNumChannels) + " node channels";
    }
    warnings.push_back(name + ": animation \"" + title + "\" (" + seconds + " s, " + what +
                       ") not kept: Mien's clips animate muscle primitives, not morph-target weights" +
                       (animation->mNumMorphMeshChannels > 0 ? " (its targets are kept: show one with --morph)" : ""));
  }
  if (scene.mNumAnimations > listed)
  {
    warnings.push_back(name + ": " + std::to_string(scene.mNumAnimations - listed) + " more animations not kept");
  }
}

} // namespace mien::plugin
