#pragma once

#include <vtkOpenGLPolyDataMapper.h>

#include <array>

namespace mien::render
{

// The skin's and the eyes' mapper: VTK's OpenGL poly-data mapper that keeps its index buffers
// while only the points and normals move.
//
// Why: VTK 9.1's BuildIBO compares a state that still holds the input's modification time from
// the vertex-buffer check before it, so every new pose rebuilt every index buffer (six million
// indices a frame on a 1M-vertex face). This mapper asks for them to be rebuilt only when what
// they are made of changes: the cell arrays, the representation, edge flags and edge and vertex
// visibility, or the input itself.
class PoseMapper : public vtkOpenGLPolyDataMapper
{
public:
  static PoseMapper* New();
  vtkTypeMacro(PoseMapper, vtkOpenGLPolyDataMapper)

  void ReleaseGraphicsResources(vtkWindow* window) override;

  // How many times the index buffers were built (for the tests).
  int indexBufferBuilds() const { return indexBufferBuilds_; }

protected:
  PoseMapper() = default;
  void BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) override;

private:
  using Key = std::array<vtkMTimeType, 12>;
  Key key(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) const;

  Key built_{};
  bool haveBuilt_ = false;
  int indexBufferBuilds_ = 0;
};

} // namespace mien::render
