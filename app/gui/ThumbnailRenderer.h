#pragma once
// Small offscreen renders of the face in a pose: the expression library's thumbnails. One
// offscreen window for all of them (creating a GL context is the slow part).

#include "model/rig/Face.h"
#include "model/rig/Primitive.h"

#include <QImage>

#include <memory>

namespace mien::gui
{

class ThumbnailRenderer
{
public:
  explicit ThumbnailRenderer(int size = 96);
  ~ThumbnailRenderer();

  // The face to draw; must stay alive until the next setFace. Null drops it.
  void setFace(const model::Face* face);
  QImage render(const model::PrimitiveValues& values);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace mien::gui
