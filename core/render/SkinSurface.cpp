#include "SkinSurface.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace mien::render
{

vtkSmartPointer<vtkFloatArray> textureCoordinates(const Face& face)
{
  if (face.uvs.cols() == 0 || face.uvs.cols() != face.mesh.vertexCount())
  {
    return nullptr;
  }
  auto uvs = vtkSmartPointer<vtkFloatArray>::New();
  uvs->SetName("TCoords");
  uvs->SetNumberOfComponents(2);
  uvs->SetNumberOfTuples(face.uvs.cols());
  std::copy(face.uvs.data(), face.uvs.data() + face.uvs.size(), uvs->GetPointer(0));
  return uvs;
}

vtkSmartPointer<vtkTexture> loadTexture(const std::filesystem::path& file, std::string& error)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
  {
    error = file.string() + ": texture not found";
    return nullptr;
  }
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(file.c_str()));
  if (!reader)
  {
    error = file.string() + ": not an image VTK can read (PNG, JPEG, BMP, TIFF, ...)";
    return nullptr;
  }
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || image->GetPointData()->GetScalars() == nullptr)
  {
    error = file.string() + ": the image could not be read";
    return nullptr;
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  texture->MipmapOn();
  texture->RepeatOn();
  return texture;
}

vtkSmartPointer<vtkUnsignedCharArray> partColours(const Face& face, const std::array<double, 3>& fallback)
{
  const bool anyColour =
    std::any_of(face.parts.begin(), face.parts.end(), [](const MeshPart& p) { return p.colour.has_value(); });
  if (!anyColour)
  {
    return nullptr;
  }
  const auto byte = [](double c) { return static_cast<unsigned char>(std::lround(255.0 * std::clamp(c, 0.0, 1.0))); };
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("PartColours");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(face.mesh.triangleCount());
  const unsigned char plain[3] = {byte(fallback[0]), byte(fallback[1]), byte(fallback[2])};
  for (vtkIdType t = 0; t < face.mesh.triangleCount(); ++t)
  {
    colours->SetTypedTuple(t, plain);
  }
  for (const MeshPart& part : face.parts)
  {
    if (!part.colour)
    {
      continue;
    }
    const unsigned char rgb[3] = {byte((*part.colour)[0]), byte((*part.colour)[1]), byte((*part.colour)[2])};
    for (int t : part.triangles)
    {
      if (t >= 0 && t < face.mesh.triangleCount())
      {
        colours->SetTypedTuple(t, rgb);
      }
    }
  }
  return colours;
}

vtkSmartPointer<vtkCellArray> visibleCells(const Face& face, const std::vector<std::string>& hiddenParts,
                                           std::vector<int>& cellTriangle)
{
  std::vector<char> hidden(static_cast<size_t>(face.mesh.triangleCount()), 0);
  for (const MeshPart& part : face.parts)
  {
    if (std::find(hiddenParts.begin(), hiddenParts.end(), part.name) == hiddenParts.end())
    {
      continue;
    }
    for (int t : part.triangles)
    {
      if (t >= 0 && t < face.mesh.triangleCount())
      {
        hidden[static_cast<size_t>(t)] = 1;
      }
    }
  }
  cellTriangle.clear();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->AllocateExact(face.mesh.triangleCount(), 3 * face.mesh.triangleCount());
  for (int t = 0; t < face.mesh.triangleCount(); ++t)
  {
    if (hidden[static_cast<size_t>(t)] != 0)
    {
      continue;
    }
    const auto tri = face.mesh.triangles().col(t);
    const vtkIdType ids[3] = {tri[0], tri[1], tri[2]};
    cells->InsertNextCell(3, ids);
    cellTriangle.push_back(t);
  }
  return cells;
}

} // namespace mien::render
