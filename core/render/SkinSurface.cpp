#include "render/SkinSurface.h"

#include <vtkCellArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkJPEGReader.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include "model/base/AtomicFile.h"
#include "model/base/Limits.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mien::render
{

vtkSmartPointer<vtkFloatArray> textureCoordinates(const model::Face& face)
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

namespace
{

vtkSmartPointer<vtkTexture> textureOf(vtkImageData* image)
{
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  texture->MipmapOn();
  texture->RepeatOn();
  return texture;
}

// What the reader read, as a texture, or null with `error` when it read nothing.
vtkSmartPointer<vtkTexture> textureFrom(vtkImageReader2& reader, const std::string& source, std::string& error)
{
  // The pipeline's verdict: a reader that fails may still leave the dimensions of its header.
  if (reader.GetExecutive()->Update() == 0)
  {
    error = source + ": the image could not be read";
    return nullptr;
  }
  // A copy of its own: the reader (and the memory it may have read from) can go.
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader.GetOutput());
  int dims[3] = {0, 0, 0};
  image->GetDimensions(dims);
  if (dims[0] <= 0 || dims[1] <= 0 || image->GetPointData()->GetScalars() == nullptr)
  {
    error = source + ": the image could not be read";
    return nullptr;
  }
  return textureOf(image);
}

// PNG through libpng's simplified API rather than vtkPNGReader: VTK 9.1's reader crashes on a
// malformed PNG (after libpng reports the error it frees its structures twice), and an imported
// file can hold any bytes. RGB, or RGBA when the image has alpha, as vtkPNGReader gives; rows
// bottom first, as VTK lays images out.
vtkSmartPointer<vtkTexture> decodePng(const std::string& bytes, const std::string& source, std::string& error)
{
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0)
  {
    error = source + ": not a readable PNG image (" + png.message + ")";
    return nullptr;
  }
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  // 8k a side is a large face texture; the bound keeps a lying header from costing more than
  // 256 MB before the data proves it false.
  constexpr png_uint_32 maxSide = 8192;
  if (png.width > maxSide || png.height > maxSide)
  {
    png_image_free(&png);
    error = source + ": the image is " + std::to_string(png.width) + " x " + std::to_string(png.height) +
            " pixels, more than " + std::to_string(maxSide) + " on a side";
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(png.width), static_cast<int>(png.height), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, alpha ? 4 : 3);
  const png_int_32 stride = static_cast<png_int_32>(PNG_IMAGE_ROW_STRIDE(png));
  // A negative stride: the bottom row first in the buffer.
  if (png_image_finish_read(&png, nullptr, image->GetScalarPointer(), -stride, nullptr) == 0)
  {
    error = source + ": not a readable PNG image (" + png.message + ")";
    png_image_free(&png);
    return nullptr;
  }
  return textureOf(image);
}

} // namespace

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
  // A PNG file goes the safe way too (see decodePng).
  std::string head(8, '\0');
  if (std::FILE* in = std::fopen(file.c_str(), "rb"))
  {
    head.resize(std::fread(head.data(), 1, head.size(), in));
    std::fclose(in);
  }
  if (model::imageFormatOf(head) == model::ImageFormat::png)
  {
    try
    {
      return decodePng(model::readFile(file, model::limits::maxFileBytes), file.string(), error);
    }
    catch (const std::exception& e)
    {
      error = e.what();
      return nullptr;
    }
  }
  reader->SetFileName(file.c_str());
  return textureFrom(*reader, file.string(), error);
}

vtkSmartPointer<vtkTexture> loadTexture(const model::EmbeddedImage& image, const std::string& source,
                                        std::string& error)
{
  // By the bytes themselves, whatever the file claimed.
  switch (model::imageFormatOf(image.bytes))
  {
    case model::ImageFormat::png: return decodePng(image.bytes, source, error);
    case model::ImageFormat::jpeg: break;
    case model::ImageFormat::none: error = source + ": the embedded texture is neither PNG nor JPEG"; return nullptr;
  }
  auto reader = vtkSmartPointer<vtkJPEGReader>::New();
  reader->SetMemoryBuffer(image.bytes.data());
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(image.bytes.size()));
  return textureFrom(*reader, source, error);
}

vtkSmartPointer<vtkTexture> loadTexture(const model::Face& face, std::string& error)
{
  if (!face.baseColourImage.empty())
  {
    return loadTexture(face.baseColourImage, "the embedded base-colour image", error);
  }
  if (!face.baseColourTexture.empty())
  {
    return loadTexture(face.baseColourTexture, error);
  }
  return nullptr;
}

vtkSmartPointer<vtkUnsignedCharArray> partColours(const model::Face& face, const std::array<double, 3>& fallback)
{
  const bool anyColour =
    std::any_of(face.parts.begin(), face.parts.end(), [](const model::MeshPart& p) { return p.colour.has_value(); });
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
  for (const model::MeshPart& part : face.parts)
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

vtkSmartPointer<vtkCellArray> visibleCells(const model::Face& face, const std::vector<std::string>& hiddenParts,
                                           std::vector<int>& cellTriangle)
{
  std::vector<char> hidden(static_cast<size_t>(face.mesh.triangleCount()), 0);
  for (const model::MeshPart& part : face.parts)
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
