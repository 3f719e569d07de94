#include "render/PoseMapper.h"

#include <vtkActor.h>
#include <vtkBoundingBox.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkHardwareSelector.h>
#include <vtkMath.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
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
#include <iomanip>
#include <locale>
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

void PoseMapper::setSkinGrain(const std::string& restArray, float frequency)
{
  if (restArray == grainArray_ && frequency == grainFrequency_)
  {
    return;
  }
  if (!grainArray_.empty())
  {
    RemoveVertexAttributeMapping("skinRestMC");
  }
  grainArray_ = restArray;
  grainFrequency_ = frequency;
  if (!grainArray_.empty())
  {
    MapDataArrayToVertexAttribute("skinRestMC", grainArray_.c_str(), vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  }
  Modified();
}

namespace
{

// Smooth value noise in [0, 1] on a hashed lattice (a hash without sines: the same on every
// card), trilinear with smoothstep weights.
constexpr const char* grainFunctions = R"(
float skinHash(vec3 p)
{
  p = fract(p * 0.1031);
  p += dot(p, p.zyx + 31.32);
  return fract((p.x + p.y) * p.z);
}
float skinNoise(vec3 p)
{
  vec3 i = floor(p);
  vec3 f = fract(p);
  f = f * f * (3.0 - 2.0 * f);
  return mix(mix(mix(skinHash(i), skinHash(i + vec3(1.0, 0.0, 0.0)), f.x),
                 mix(skinHash(i + vec3(0.0, 1.0, 0.0)), skinHash(i + vec3(1.0, 1.0, 0.0)), f.x), f.y),
             mix(mix(skinHash(i + vec3(0.0, 0.0, 1.0)), skinHash(i + vec3(1.0, 0.0, 1.0)), f.x),
                 mix(skinHash(i + vec3(0.0, 1.0, 1.0)), skinHash(i + vec3(1.0, 1.0, 1.0)), f.x), f.y), f.z);
}
)";

} // namespace

std::string PoseMapper::skinLightingCode(int lights, bool grain)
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
    code
      << "  skinL = -lightDirectionVC" << i << ";\n"
      << "  skinNdL = dot(skinN, skinL);\n"
         "  diffuse += max(vec3(0.0), (vec3(skinNdL) + skinWrap) / (vec3(1.0) + skinWrap)) * lightColor"
      << i << ";\n"
      << "  skinH = normalize(skinL + skinV);\n"
         "  skinNdH = pow(max(0.0, dot(skinN, skinH)), specularPower);\n"
         "  skinFresnel = 1.0 - max(0.0, dot(skinV, skinH));\n"
         "  skinFresnel = 0.25 + 0.75 * skinFresnel * skinFresnel * skinFresnel * skinFresnel * skinFresnel;\n"
         "  skinSharp = skinNdH * skinNdH * skinNdH;\n"
         "  specular += smoothstep(0.0, 0.25, skinNdL) * skinFresnel * (0.6 * skinNdH + 0.8 * skinSharp * skinSharp) * "
         "lightColor"
      << i << ";\n";
  }
  if (grain)
  {
    // Two octaves: patches of sheen a few cells across and a finer tooth over them.
    code << "  float skinGrain = skinNoise(skinRestVSOutput * skinGrainFrequency);\n"
            "  float skinTooth = skinNoise(skinRestVSOutput * (2.9 * skinGrainFrequency) + vec3(17.0));\n"
            "  specular *= mix(0.35, 1.45, skinGrain) * mix(0.7, 1.15, skinTooth);\n";
  }
  code << "  vec3 skinAmbient = ambientColor * (0.85 + 0.2 * skinN.y);\n"
          // Light bounced up from the body (a warm reflector below the frame) into what faces
          // down, so the nose's and the chin's undersides are shade, not holes.
          "  diffuse += vec3(0.24, 0.18, 0.15) * max(0.0, -skinN.y) * max(0.0, skinN.z + 0.3);\n"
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
  skinGrainInUse_ = false;
  if (!skinShading_ || skinShaderFailed_)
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
  // The rest position reaches the fragments straight from the vertex shader: not through a
  // geometry shader (VTK writes one for some line and point styles).
  const bool geometryShader = shaders.count(vtkShader::Geometry) != 0 && shaders[vtkShader::Geometry] &&
                              !shaders[vtkShader::Geometry]->GetSource().empty();
  const bool grain = !grainArray_.empty() && grainFrequency_ > 0 && !geometryShader && GetInput() &&
                     GetInput()->GetPointData()->GetArray(grainArray_.c_str()) != nullptr;
  source.replace(begin, end + last.size() - begin, skinLightingCode(lights, grain));
  if (grain)
  {
    // The rest position goes from the vertex shader to the fragments as it is, declared before
    // main and copied at its start.
    std::string vertex = shaders[vtkShader::Vertex]->GetSource();
    const size_t vertexMain = vertex.find("void main()");
    const size_t fragmentMain = source.find("void main()");
    const size_t vertexBody = vertexMain == std::string::npos ? std::string::npos : vertex.find('{', vertexMain);
    if (vertexBody != std::string::npos && fragmentMain != std::string::npos)
    {
      vertex.insert(vertexBody + 1, "\n  skinRestVSOutput = skinRestMC;\n");
      vertex.insert(vertexMain, "in vec3 skinRestMC;\nout vec3 skinRestVSOutput;\n");
      shaders[vtkShader::Vertex]->SetSource(vertex);
      std::ostringstream declarations;
      declarations.imbue(std::locale::classic());
      declarations << std::fixed << std::setprecision(6);
      declarations << "in vec3 skinRestVSOutput;\nconst float skinGrainFrequency = " << grainFrequency_ << ";\n"
                   << grainFunctions;
      source.insert(fragmentMain, declarations.str());
      skinGrainInUse_ = true;
    }
    else
    {
      source = shaders[vtkShader::Fragment]->GetSource(); // no grain where main is not found
      source.replace(begin, end + last.size() - begin, skinLightingCode(lights, false));
    }
  }
  shaders[vtkShader::Fragment]->SetSource(source);
  skinShaderInUse_ = true;
}

// The shaders as VTK builds them, with the skin material; then tried at once through the window's
// shader cache (which keeps the program for the draw). VTK 9.1 does not survive a program that
// fails to build at the draw, so one that fails here is built again without the material.
void PoseMapper::BuildShaders(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor)
{
  vtkOpenGLPolyDataMapper::BuildShaders(shaders, renderer, actor);
  auto* window = renderer ? vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow()) : nullptr;
  if (!skinShaderInUse_ || !window)
  {
    return;
  }
  if (window->GetShaderCache()->ReadyShaderProgram(shaders, nullptr) == nullptr)
  {
    skinShaderFailed_ = true; // its compiler's message has gone to VTK's message sink
    skinShaderInUse_ = false;
    skinGrainInUse_ = false;
    vtkOpenGLPolyDataMapper::BuildShaders(shaders, renderer, actor);
  }
}

void PoseMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  haveBuilt_ = false; // the buffers go with the context
  vtkOpenGLPolyDataMapper::ReleaseGraphicsResources(window);
}

} // namespace mien::render
