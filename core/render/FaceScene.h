#pragma once
// The VTK scene of a face: skin, eyeballs and the helper glyphs (muscles, normals, tags).
// Built once from a Face; after that a pose only overwrites the point and normal arrays in
// place (no new polydata, no pipeline rebuild), and display changes only flip actor state.
// Glyphs go through vtkGlyph3DMapper: one actor per kind, not one per item.

#include "model/rig/Face.h"
#include "model/rig/MuscleShapes.h"
#include "model/rig/Primitive.h"
#include "render/DisplaySettings.h"

#include <array>
#include <memory>
#include <vector>

class vtkRenderer;

namespace mien::render
{

// What lies under a point of the view.
struct Pick
{
  enum class Kind
  {
    None,
    Vertex,     // a skin vertex (`index`); `tag` is the first tag holding it, or -1
    MuscleHead, // a muscle's head handle (`index` is the muscle)
    MuscleTail,
    MuscleShape, // a handle of the selected sphincter or sheet (`index` the muscle, `handle` which)
    Pivot,       // a rig pivot handle (`pivot`)
  };
  Kind kind = Kind::None;
  int index = -1;
  int tag = -1;
  model::MuscleHandle handle = model::MuscleHandle::Head;   // the three muscle kinds
  Eigen::Vector3f handlePosition = Eigen::Vector3f::Zero(); // where that handle is
  model::Pivot pivot = model::Pivot::JawHinge;              // Pivot only
  Eigen::Vector3f position = Eigen::Vector3f::Zero();       // the hit point on the posed skin (Vertex only)
  Eigen::Vector3f restPosition = Eigen::Vector3f::Zero();   // the same point of the rest shape
};

class FaceScene
{
public:
  // `face` must outlive the scene.
  explicit FaceScene(const model::Face& face);
  ~FaceScene();
  FaceScene(const FaceScene&) = delete;
  FaceScene& operator=(const FaceScene&) = delete;

  // The skin, eyes and glyphs go into `renderer`; the editing handles (the selected muscle's
  // cone and handles, the pivots) into `overlay` when given — a renderer on a higher layer with
  // the same camera, so they stay visible inside the head — else into `renderer` too.
  void addTo(vtkRenderer* renderer, vtkRenderer* overlay = nullptr);
  // The evaluated pose (and the primitive values, for the muscle glyphs' colours).
  void setPose(const model::PosedFace& posed, const model::PrimitiveValues& values);
  void setDisplay(const DisplaySettings& display);

  // A value per skin vertex drawn as colour over the skin (white at 0 to deep red at `maximum`
  // and above), e.g. an analysis's residual; it replaces the skin's texture and colours while
  // shown. Empty values clear it. Values of another count than the skin's vertices are refused
  // (std::invalid_argument).
  void setSkinValues(const std::vector<float>& values, float maximum);
  bool showsSkinValues() const;

  // The rig's muscles or the tag set changed (edited in the workstation): glyphs follow.
  void rigChanged();
  void tagsChanged();
  // The muscle editor's selection: its region of influence, fall-off and handles are drawn (a
  // linear muscle's cone and rings, a sphincter's ellipse, a sheet's rectangle); -1 for none.
  void setSelectedMuscle(int muscle);
  int selectedMuscle() const;
  // Handles for the rig's pivots that are placed by dragging: the jaw hinge, the lids and the
  // neck. Shown (and pickable) on demand. (Eye centres belong to the eyeball meshes: they move
  // with them, not alone; the jaw's axis is a direction, set in the muscle editor.)
  void setPivotHandlesVisible(bool visible);
  static constexpr std::array<model::Pivot, 4> pivotHandles{model::Pivot::JawHinge, model::Pivot::LeftEyelid,
                                                            model::Pivot::RightEyelid, model::Pivot::Neck};
  // Landmarks drawn as small spheres at `points` (rest-space positions, e.g. the Landmarks tool's
  // placed ones); the one at `highlighted` (an index into `points`, or -1) larger and in another
  // colour. Empty points hide them. They are not pickable: a click goes through to the skin.
  void setLandmarkPoints(const std::vector<Eigen::Vector3f>& points, int highlighted = -1);
  int landmarkPointsShown() const;
  // Another surface drawn over the face as a translucent orange ghost, for checking a fit (the warped default
  // face over the mesh it was rigged onto); not pickable. Empty triangles hide it.
  void setGuideMesh(const Eigen::Matrix3Xf& positions, const Eigen::Matrix3Xi& triangles);
  int guideTrianglesShown() const;
  // The face's bounding-box diagonal (glyphs and handles scale with it).
  double size() const;
  const DisplaySettings& display() const;
  // How many normals the normals display draws (DisplaySettings::normalsEvery); 0 until they
  // are first shown.
  int normalsShown() const;
  // Whether the skin's last shader was built with the skin material (PoseMapper::setSkinShading);
  // false before the first render and in the unlit modes. VTK's shader text is matched, so a VTK
  // that writes it differently falls back to its own lighting; the render tests check this.
  bool skinMaterialInUse() const;
  // Whether that material had its grain (the sheen broken up over the rest surface).
  bool skinGrainInUse() const;
  // What the scene could not show as the face asks (a texture that is missing or unreadable).
  const std::vector<std::string>& warnings() const;

  // Picking for the workstation, at display coordinates (pixels, origin bottom left) of
  // `renderer`, which must hold this scene and have been rendered. Muscle handles (when muscles
  // are shown) win within `handlePixels`; otherwise the skin vertex nearest the hit point.
  Pick pick(vtkRenderer* renderer, double x, double y, double handlePixels = 8.0) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace mien::render
