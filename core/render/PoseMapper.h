#pragma once

#include <vtkOpenGLPolyDataMapper.h>

#include <array>
#include <map>
#include <string>
#include <vector>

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

  // Chooses how positions go to the card from the mesh's rest bounds (x0, x1, y0, y1, z0, z1).
  // VTK's automatic shift and scale turns on for any mesh wider than about 32 units (every head
  // in millimetres) and then packs the positions value by value on every pose, where a mesh
  // near the origin could go as it is. It is needed only for a mesh far from the origin for its
  // size, where float positions would lose precision: kept for those.
  void fitShiftScaleTo(const double bounds[6]);

  // How many times the index buffers were built (for the tests).
  int indexBufferBuilds() const { return indexBufferBuilds_; }

  // Skin shading (the skin's mapper; off for the eyes): VTK's Phong lighting of directional
  // lights replaced by a skin material. Diffuse light wraps past the terminator, red furthest
  // (light scattered under the skin comes out red), so shadows edge warm instead of grey; the
  // ambient term is brighter facing up than facing down, and a little warm light bounces up
  // into what faces down (the nose's and chin's undersides); the highlight is broad and dim, a
  // Blinn lobe with a Fresnel rise at grazing angles and a sharper lobe over it, so the skin has
  // a sheen instead of one plastic highlight. Unlit modes (comic, x-ray) and positional lights
  // keep VTK's own code, and so does a mapper whose skin shader failed to build.
  void setSkinShading(bool on);
  // The skin material's grain: its sheen broken up by two octaves of smooth noise over the rest
  // surface (the input's point array `restArray`, 3 floats a point, which Loop subdivision
  // carries), `frequency` cells per length unit, so the highlight reads as skin, not as a glaze;
  // fixed to the skin as it moves. Empty name: no grain (the material as it is).
  void setSkinGrain(const std::string& restArray, float frequency);
  // Whether the last shader built for a lit surface used the skin material (for the tests).
  bool skinShaderInUse() const { return skinShaderInUse_; }
  // Whether that shader had the grain too (setSkinGrain, with its array in the input).
  bool skinGrainInUse() const { return skinGrainInUse_; }
  // Whether a skin shader failed to build (VTK's or the driver's shader compiler refused it):
  // from then on this mapper draws with VTK's own lighting, so the skin is still drawn. (A
  // frequency that is not finite makes such a shader: the tests use it.)
  bool skinShaderFailed() const { return skinShaderFailed_; }
  // The skin material's lighting for `lights` directional lights (the fragment shader's
  // //VTK::Light::Impl); exposed for the tests.
  static std::string skinLightingCode(int lights, bool grain = false);

protected:
  PoseMapper() = default;
  void BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) override;
  void ComputeBounds() override;
  void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer,
                          vtkActor* actor) override;
  void BuildShaders(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor) override;

private:
  using Key = std::array<vtkMTimeType, 12>;
  Key key(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) const;

  // The points the input's cells use, for the cells as they were at usedKey_.
  std::array<vtkMTimeType, 6> usedKey_{};
  std::vector<unsigned char> used_;
  bool allUsed_ = false;

  Key built_{};
  bool haveBuilt_ = false;
  int indexBufferBuilds_ = 0;
  bool skinShading_ = false;
  bool skinShaderInUse_ = false;
  bool skinGrainInUse_ = false;
  bool skinShaderFailed_ = false;
  std::string grainArray_;
  float grainFrequency_ = 0;
};

} // namespace mien::render
