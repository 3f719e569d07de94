#pragma once
// glTF 2.0 out (.gltf JSON or .glb binary, through tinygltf): the rest skin with its UVs,
// colours, parts and base-colour image, the eyeballs, every library expression as a morph
// target, and every clip as an animation of morph weights (see MorphPlan.h for the mapping).

#include "plugin/Plugin.h"

namespace mien::plugin
{

std::unique_ptr<Exporter> makeGltfExporter();

} // namespace mien::plugin
