#pragma once
// What the muscle editor shows for the selected muscle. A linear muscle: the cone of its zone of
// influence out to the fall-off end, the rings where the fall-off starts and ends (the cone meets
// the spheres of those radii about the tail), and the head and tail handles the user drags. A
// sphincter or sheet: its region filled (the ellipse, the rectangle), its outline with the fibres,
// the fall-off starts and the faces of the depth slab as lines, and its handles
// (model::muscleHandles: centre and axes, origin, fibre end and corners).

#include "model/rig/Muscle.h"

#include <vtkSmartPointer.h>

#include <memory>

class vtkActor;
class vtkRenderer;

namespace mien::render
{

class MuscleHighlight
{
public:
  MuscleHighlight();
  ~MuscleHighlight();
  MuscleHighlight(const MuscleHighlight&) = delete;
  MuscleHighlight& operator=(const MuscleHighlight&) = delete;

  void addTo(vtkRenderer* renderer);
  // `handleRadius` sizes the handle spheres (a fraction of the face's size).
  void show(const model::Muscle& muscle, double handleRadius);
  void hide();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace mien::render
