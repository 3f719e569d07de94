#include "render/SkinSurface.h"

#include <vtkCellArray.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageReader2.h>
#include <vtkImageReader2Factory.h>
#include <vtkPointData.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include "model/base/AtomicFile.h"
#include "model/base/Limits.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <jpeglib.h> // after <cstdio>: it needs FILE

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

// JPEG through libjpeg with its own memory source rather than vtkJPEGReader: VTK 9.1's memory
// source reads past the end of a cut-short buffer (valgrind: invalid reads in jpeg_read_header;
// now and then a crash), where jpeg_mem_src ends the data with a fake end-of-image marker. The
// decoding keeps to trivially destructible locals, since an error leaves it by longjmp.
struct JpegError
{
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

struct DecodedJpeg
{
  unsigned width = 0, height = 0;
  int components = 0;              // 1 (grey) or 3 (RGB)
  unsigned char* pixels = nullptr; // rows top first, std::malloc'ed; the caller frees them
};

void dropWarning(j_common_ptr)
{
} // libjpeg would print its warnings (a cut-short file) on stderr

void leaveOnError(j_common_ptr info)
{
  auto* error = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, error->message);
  std::longjmp(error->jump, 1);
}

bool readJpeg(const unsigned char* bytes, size_t size, unsigned maxSide, DecodedJpeg& out, JpegError& error)
{
  jpeg_decompress_struct info;
  info.err = jpeg_std_error(&error.manager);
  error.manager.error_exit = leaveOnError;
  error.manager.output_message = dropWarning;
  error.message[0] = '\0';
  if (setjmp(error.jump) != 0)
  {
    jpeg_destroy_decompress(&info);
    std::free(out.pixels);
    out.pixels = nullptr;
    return false;
  }
  jpeg_create_decompress(&info);
  jpeg_mem_src(&info, bytes, static_cast<unsigned long>(size));
  jpeg_read_header(&info, TRUE);
  info.out_color_space = info.num_components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  if (info.image_width > maxSide || info.image_height > maxSide)
  {
    std::snprintf(error.message, sizeof error.message, "%u x %u pixels, more than %u on a side", info.image_width,
                  info.image_height, maxSide);
    jpeg_destroy_decompress(&info);
    return false;
  }
  jpeg_start_decompress(&info);
  out.width = info.output_width;
  out.height = info.output_height;
  out.components = info.output_components;
  const size_t stride = static_cast<size_t>(out.width) * static_cast<size_t>(out.components);
  out.pixels = static_cast<unsigned char*>(std::malloc(stride * out.height));
  if (out.pixels == nullptr)
  {
    std::snprintf(error.message, sizeof error.message, "out of memory");
    jpeg_destroy_decompress(&info);
    return false;
  }
  while (info.output_scanline < info.output_height)
  {
    JSAMPROW row = out.pixels + stride * info.output_scanline;
    jpeg_read_scanlines(&info, &row, 1);
  }
  jpeg_finish_decompress(&info);
  jpeg_destroy_decompress(&info);
  return true;
}

// RGB (or grey) as vtkJPEGReader gives; rows bottom first, as VTK lays images out.
vtkSmartPointer<vtkTexture> decodeJpeg(const std::string& bytes, const std::string& source, std::string& error)
{
  constexpr unsigned maxSide = 8192; // as decodePng's
  DecodedJpeg jpeg;
  JpegError failure{};
  if (!readJpeg(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), maxSide, jpeg, failure))
  {
    error = source + ": not a readable JPEG image (" + failure.message + ")";
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(static_cast<int>(jpeg.width), static_cast<int>(jpeg.height), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, jpeg.components);
  const size_t stride = static_cast<size_t>(jpeg.width) * static_cast<size_t>(jpeg.components);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (unsigned y = 0; y < jpeg.height; ++y)
  {
    std::memcpy(pixels + stride * (jpeg.height - 1 - y), jpeg.pixels + stride * y, stride);
  }
  std::free(jpeg.pixels);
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
  // A PNG or JPEG file goes the safe way too (see decodePng, decodeJpeg).
  std::string head(8, '\0');
  if (std::FILE* in = std::fopen(file.c_str(), "rb"))
  {
    head.resize(std::fread(head.data(), 1, head.size(), in));
    std::fclose(in);
  }
  if (const model::ImageFormat format = model::imageFormatOf(head); format != model::ImageFormat::none)
  {
    try
    {
      const std::string bytes = model::readFile(file, model::limits::maxFileBytes);
      return format == model::ImageFormat::png ? decodePng(bytes, file.string(), error)
                                               : decodeJpeg(bytes, file.string(), error);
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
    case model::ImageFormat::jpeg: return decodeJpeg(image.bytes, source, error);
    case model::ImageFormat::none: break;
  }
  error = source + ": the embedded texture is neither PNG nor JPEG";
  return nullptr;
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
