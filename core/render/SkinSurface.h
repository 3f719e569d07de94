#pragma once
// What covers the skin besides its shape: the base-colour texture on its UVs, the parts'
// material colours, and which parts are shown. Kept apart from FaceScene, which only wires these
// into its pipeline.

#include "model/rig/Face.h"

#include <vtkSmartPointer.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

class vtkCellArray;
class vtkFloatArray;
class vtkTexture;
class vtkUnsignedCharArray;

namespace mien::render
{

// The face's UVs as VTK texture coordinates, or null when it has none.
vtkSmartPointer<vtkFloatArray> textureCoordinates(const model::Face& face);

// The base-colour image (PNG, JPEG, or any format VTK's image reader factory knows), or null with
// `error` saying why (no such file, unreadable).
vtkSmartPointer<vtkTexture> loadTexture(const std::filesystem::path& file, std::string& error);
// The same from an image embedded in the imported file (PNG or JPEG bytes, decoded from memory);
// `source` names it in the error.
vtkSmartPointer<vtkTexture> loadTexture(const model::EmbeddedImage& image, const std::string& source,
                                        std::string& error);
// The face's texture: its embedded image, else its image file; null without either (error empty)
// or when it cannot be read (error says why).
vtkSmartPointer<vtkTexture> loadTexture(const model::Face& face, std::string& error);

// One colour per skin triangle, from its part's material colour (`fallback` where the part has
// none or the triangle is in no part); null when no part has a colour.
vtkSmartPointer<vtkUnsignedCharArray> partColours(const model::Face& face, const std::array<double, 3>& fallback);

// The skin's triangles except those of the hidden parts; `cellTriangle[c]` is the triangle drawn
// as cell c (cells follow triangle order). Names that are no part are ignored.
vtkSmartPointer<vtkCellArray> visibleCells(const model::Face& face, const std::vector<std::string>& hiddenParts,
                                           std::vector<int>& cellTriangle);

} // namespace mien::render
