#pragma once
// The VTK scene of a face: skin, eyeballs and the helper glyphs (muscles, normals, tags).
// Built once from a Face; after that a pose only overwrites the point and normal arrays in
// place (no new polydata, no pipeline rebuild), and display changes only flip actor state.
// Glyphs go through vtkGlyph3DMapper: one actor per kind, not one per item.

#include "DisplaySettings.h"
#include "Face.h"
#include "Primitive.h"

#include <memory>

class vtkRenderer;

namespace mien::render
{

class FaceScene
{
public:
  // `face` must outlive the scene.
  explicit FaceScene(const Face& face);
  ~FaceScene();
  FaceScene(const FaceScene&) = delete;
  FaceScene& operator=(const FaceScene&) = delete;

  void addTo(vtkRenderer* renderer);
  // The evaluated pose (and the primitive values, for the muscle glyphs' colours).
  void setPose(const PosedFace& posed, const PrimitiveValues& values);
  void setDisplay(const DisplaySettings& display);
  const DisplaySettings& display() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace mien::render
