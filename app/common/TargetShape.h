#pragma once
// A target shape for expression analysis, read from a file the importers know: a posed copy of
// the face's mesh (the same vertices in the same order; the face's followed by its eyeballs', as
// `mien export` writes a posed mesh, is accepted and the eyeballs left out). Shared by `mien
// analyze` and the workstation's Analysis panel.

#include "model/rig/Face.h"

#include <filesystem>

namespace mien::app
{

// The target's skin positions (3 × the face's vertex count). Throws std::runtime_error naming the
// file for one of another vertex count, or whose triangles are not the face's (the same count of
// vertices in another order), and the importers' errors for a file they cannot read.
Eigen::Matrix3Xf readTargetShape(const std::filesystem::path& path, const model::Face& face);

} // namespace mien::app
