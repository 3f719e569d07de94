#pragma once
// A target shape for expression analysis, read from a file the importers know: a posed copy of
// the face's mesh (the same vertices in the same order; the face's followed by its eyeballs', as
// `mien export` writes a posed mesh, is accepted and the eyeballs left out). Shared by `mien
// analyze` and the workstation's Analysis panel.

#include "model/analysis/ExpressionFit.h"
#include "model/rig/Face.h"

#include <filesystem>

namespace mien::app
{

// The target's skin positions (3 × the face's vertex count). Throws std::runtime_error naming the
// file for one of another vertex count, or whose triangles are not the face's (the same count of
// vertices in another order), and the importers' errors for a file they cannot read.
Eigen::Matrix3Xf readTargetShape(const std::filesystem::path& path, const model::Face& face);

// A sparse target by landmarks (points a tracker gives, or an expression scanned on a mesh of any
// topology): for each landmark of the file at `landmarksPath` (JSON, docs/landmarks.md), the
// face's own landmark of that name is to go to the file's point, or, with `meshPath`, to where
// the file's landmark is on that mesh (a vertex index or a point). The face's landmarks must be
// on vertices (the default face's and a rigged project's are). Throws std::runtime_error naming
// the file and the landmark: a name the face has no landmark for (with the face's names), a
// vertex index without a mesh, an empty file, a face without landmarks.
model::FitTarget readLandmarkTarget(const std::filesystem::path& landmarksPath, const model::Face& face,
                                    const std::filesystem::path& meshPath = {});

// A sparse target on the face's own vertices (a tracker's points on a mesh it shares with the
// face): a text file of lines "VERTEX X Y Z" (blanks or commas between; a first line naming the
// columns, such as "vertex,x,y,z", and `#` comments are skipped). Throws a FileFormatError naming
// the file and line: a vertex index the face has not (with its count), one given twice, a
// coordinate that is not a finite number, a line of another length, an empty file.
model::FitTarget readPointsTarget(const std::filesystem::path& path, const model::Face& face);

} // namespace mien::app
