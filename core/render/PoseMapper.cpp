#include "render/PoseMapper.h"

#include <vtkActor.h>
#include <vtkBoundingBox.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkHardwareSelector.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLVertexBufferObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkShader.h>
#include <vtkShaderProgram.h>

#include <algorithm>
#include <cstdint>
#include <regex>
#include <sstream>

namespace mien::render
{

vtkStandardNewMacro(PoseMapper);

PoseMapper::Key PoseMapper::key(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) const
{
  const auto cellsTime = [](vtkCellArray* cells) -> vtkMTimeType {
    return cells && cells->GetNumberOfCells() ? cells->GetMTime() : 0;
  };
  const auto address = [](const void* p) { return static_cast<vtkMTimeType>(reinterpret_cast<std::uintptr_t>(p)); };
  vtkProperty* property = actor->GetProperty();
  vtkDataArray* edgeFlags = poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG);
  return {address(poly), address(poly->GetPolys()), cellsTime(poly->GetVerts()), cellsTime(poly->GetLines()),
          cellsTime(poly->GetPolys()), cellsTime(poly->GetStrips()),
          static_cast<vtkMTimeType>(property->GetRepresentation()), edgeFlags ? edgeFlags->GetMTime() : 0,
          static_cast<vtkMTimeType>(property->GetEdgeVisibility()),
          static_cast<vtkMTimeType>(property->GetVertexVisibility()),
          // A hardware selector picking points draws every primitive as points.
          address(renderer->GetSelector()),
          renderer->GetSelector() ? static_cast<vtkMTimeType>(renderer->GetSelector()->GetFieldAssociation()) : 0};
}

void PoseMapper::BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly)
{
  const Key now = key(renderer, actor, poly);
  if (haveBuilt_ && now == built_)
  {
    return; // the index buffers on the card are still those of these cells
  }
  vtkOpenGLPolyDataMapper::BuildIBO(renderer, actor, poly);
  built_ = now;
  haveBuilt_ = true;
  ++indexBufferBuilds_;
}

void PoseMapper::ComputeBounds()
{
  vtkPolyData* input = GetInput();
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  if (!points || input->GetNumberOfCells() == 0)
  {
    vtkMath::UninitializeBounds(Bounds);
    return;
  }
  const vtkIdType n = points->GetNumberOfPoints();
  vtkCellArray* arrays[4] = {input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips()};
  const std::array<vtkMTimeType, 6> key{reinterpret_cast<std::uintptr_t>(input),
                                        static_cast<vtkMTimeType>(n),
                                        arrays[0]->GetMTime(),
                                        arrays[1]->GetMTime(),
                                        arrays[2]->GetMTime(),
                                        arrays[3]->GetMTime()};
  if (key != usedKey_)
  {
    used_.assign(static_cast<size_t>(n), 0);
    for (vtkCellArray* cells : arrays)
    {
      vtkIdType size = 0;
      const vtkIdType* ids = nullptr;
      for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
      {
        cells->GetCellAtId(c, size, ids);
        for (vtkIdType i = 0; i < size; ++i)
        {
          if (ids[i] >= 0 && ids[i] < n)
          {
            used_[static_cast<size_t>(ids[i])] = 1;
          }
        }
      }
    }
    allUsed_ = std::all_of(used_.begin(), used_.end(), [](unsigned char u) { return u != 0; });
    usedKey_ = key;
  }
  if (allUsed_)
  {
    points->GetBounds(Bounds); // one pass, cached by vtkPoints until the points change again
    return;
  }
  vtkBoundingBox box;
  for (vtkIdType v = 0; v < n; ++v)
  {
    if (used_[static_cast<size_t>(v)])
    {
      box.AddPoint(points->GetPoint(v));
    }
  }
  box.GetBounds(Bounds);
}

void PoseMapper::fitShiftScaleTo(const double bounds[6])
{
  double size2 = 0;
  double offset2 = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const double extent = bounds[2 * axis + 1] - bounds[2 * axis];
    const double centre = 0.5 * (bounds[2 * axis + 1] + bounds[2 * axis]);
    size2 += extent * extent;
    offset2 += centre * centre;
  }
  // Far: the centre more than a thousand sizes away (floats keep about seven digits).
  const bool far = size2 > 0 ? offset2 / size2 > 1.0e6 : offset2 > 1.0e6;
  SetVBOShiftScaleMethod(far ? vtkOpenGLVertexBufferObject::AUTO_SHIFT_SCALE
                             : vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

void PoseMapper::setSkinShading(bool on)
{
  if (on != skinShading_)
  {
    skinShading_ = on;
    Modified(); // the shaders are rebuilt
  }
}

std::string PoseMapper::skinLightingCode(int lights)
{
  std::ostringstream code;
  code << "  vec3 skinN = normalize(normalVCVSOutput);\n"
          "  vec3 skinV = normalize(-vertexVC.xyz);\n"
          // Each channel wraps past the terminator by its own amount: red most.
          "  const vec3 skinWrap = vec3(0.26, 0.12, 0.06);\n"
          "  vec3 diffuse = vec3(0.0);\n"
          "  vec3 specular = vec3(0.0);\n"
          "  vec3 skinL;\n"
          "  vec3 skinH;\n"
          "  float skinNdL;\n"
          "  float skinNdH;\n"
          "  float skinFresnel;\n"
          "  float skinSharp;\n";
  for (int i = 0; i < lights; ++i)
  {
    // One pow per light: the sharper lobe is the broad one to the sixth, and Schlick's fifth
    // power is multiplied out (llvmpipe shades every pixel on the processor).
    code << "  skinL = -lightDirectionVC" << i << ";\n"
         << "  skinNdL = dot(skinN, skinL);\n"
            "  diffuse += max(vec3(0.0), (vec3(skinNdL) + skinWrap) / (vec3(1.0) + skinWrap)) * lightColor"
         << i << ";\n"
         << "  skinH = normalize(skinL + skinV);\n"
            "  skinNdH = pow(max(0.0, dot(skinN, skinH)), specularPower);\n"
            "  skinFresnel = 1.0 - max(0.0, dot(skinV, skinH));\n"
            "  skinFresnel = 0.4 + 0.6 * skinFresnel * skinFresnel * skinFresnel * skinFresnel * skinFresnel;\n"
            "  skinSharp = skinNdH * skinNdH * skinNdH;\n"
            "  specular += smoothstep(0.0, 0.25, skinNdL) * skinFresnel * (skinNdH + 0.5 * skinSharp * skinSharp) * "
            "lightColor"
         << i << ";\n";
  }
  code << "  vec3 skinAmbient = ambientColor * (0.85 + 0.2 * skinN.y);\n"
          "  diffuse = diffuse * diffuseColor;\n"
          "  specular = specular * specularColor;\n"
          "  gl_FragData[0] = vec4(skinAmbient + diffuse + specular, opacity);\n";
  return code.str();
}

// VTK 9.1 writes the lighting of directional lights (its "light kit" complexity) as one block
// from "vec3 diffuse = vec3(0,0,0);" to the line that writes gl_FragData[0]; with skin shading
// on, that block is replaced, for as many lights as the declarations name. Anything else (no
// lighting, a headlight alone, positional lights, PBR) is left as VTK wrote it.
void PoseMapper::ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer,
                                    vtkActor* actor)
{
  vtkOpenGLPolyDataMapper::ReplaceShaderLight(shaders, renderer, actor);
  skinShaderInUse_ = false;
  if (!skinShading_)
  {
    return;
  }
  std::string source = shaders[vtkShader::Fragment]->GetSource();
  const std::string first = "  vec3 diffuse = vec3(0,0,0);\n";
  const std::string last = "  gl_FragData[0] = vec4(ambientColor + diffuse + specular, opacity);";
  const size_t begin = source.find(first);
  const size_t end = begin == std::string::npos ? std::string::npos : source.find(last, begin);
  if (end == std::string::npos || source.find("lightPositional") != std::string::npos)
  {
    return;
  }
  static const std::regex declaration("uniform vec3 lightDirectionVC([0-9]+);");
  int lights = 0;
  for (auto it = std::sregex_iterator(source.begin(), source.end(), declaration); it != std::sregex_iterator(); ++it)
  {
    lights = std::max(lights, std::stoi((*it)[1].str()) + 1);
  }
  source.replace(begin, end + last.size() - begin, skinLightingCode(lights));
  shaders[vtkShader::Fragment]->SetSource(source);
  skinShaderInUse_ = true;
}

void PoseMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  haveBuilt_ = false; // the buffers go with the context
  vtkOpenGLPolyDataMapper::ReleaseGraphicsResources(window);
}

} // namespace mien::render
