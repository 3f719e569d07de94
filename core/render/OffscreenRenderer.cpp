#include "render/OffscreenRenderer.h"
#include "render/Lighting.h"
#include "render/VtkMessages.h"

#include "render/PngWriter.h"

#include <vtkOggTheoraWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace mien::render
{

void setUpLook(vtkRenderer* renderer)
{
  renderer->GradientBackgroundOn();
  renderer->SetBackground(0.16, 0.17, 0.20);  // bottom
  renderer->SetBackground2(0.42, 0.45, 0.51); // top
  applyLightPreset(renderer, LightPreset::studio);
}

struct OffscreenRenderer::Impl
{
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
  std::vector<vtkSmartPointer<vtkRenderer>> tiles;
  vtkSmartPointer<vtkWindowToImageFilter> videoGrab;
  vtkSmartPointer<vtkOggTheoraWriter> video;
};

OffscreenRenderer::OffscreenRenderer(int width, int height)
  : impl_((routeVtkMessages(), std::make_unique<Impl>())) // before the first VTK object

{
  impl_->window->SetOffScreenRendering(1);
  impl_->window->SetMultiSamples(0); // identical images on every machine (render tests)
  impl_->window->SetSize(width, height);
  impl_->window->AddRenderer(impl_->renderer);
  setUpLook(impl_->renderer);
}

OffscreenRenderer::~OffscreenRenderer() = default;

vtkRenderer* OffscreenRenderer::renderer()
{
  return impl_->renderer;
}

std::vector<vtkRenderer*> OffscreenRenderer::tile(int columns, int rows)
{
  std::vector<vtkRenderer*> result;
  for (int row = 0; row < rows; ++row)
  {
    for (int column = 0; column < columns; ++column)
    {
      vtkSmartPointer<vtkRenderer> r = result.empty() ? impl_->renderer : vtkSmartPointer<vtkRenderer>::New();
      if (r != impl_->renderer)
      {
        setUpLook(r);
        impl_->window->AddRenderer(r);
        impl_->tiles.push_back(r);
      }
      const double x0 = static_cast<double>(column) / columns;
      const double y1 = 1.0 - static_cast<double>(row) / rows;
      r->SetViewport(x0, y1 - 1.0 / rows, x0 + 1.0 / columns, y1);
      result.push_back(r);
    }
  }
  return result;
}

void OffscreenRenderer::render()
{
  impl_->window->Render();
}

void OffscreenRenderer::renderToCompletion()
{
  impl_->window->Render();
  impl_->window->WaitForCompletion();
}

namespace
{

// The window's back buffer as RGB, rows bottom up, into `image` (resized, its memory reused).
// vtkRenderWindow::GetPixelData reads into a vtkUnsignedCharArray, which is here made to point
// at the image's own pixels, so nothing is allocated or copied on the way.
void readPixels(vtkRenderWindow* window, RgbImage& image)
{
  const int* size = window->GetSize();
  image.width = size[0];
  image.height = size[1];
  image.rows = RowOrder::BottomUp;
  const vtkIdType count = static_cast<vtkIdType>(size[0]) * size[1] * 3;
  image.pixels.resize(static_cast<size_t>(count));
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetNumberOfComponents(3);
  array->SetArray(image.pixels.data(), count, 1); // 1: the array does not own (or free) the memory
  if (window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, array, 0) == VTK_ERROR ||
      array->GetPointer(0) != image.pixels.data())
  {
    throw std::runtime_error("cannot read the rendered image back from OpenGL");
  }
}

} // namespace

void OffscreenRenderer::grab(RgbImage& image)
{
  render();
  readPixels(impl_->window, image);
}

RgbImage OffscreenRenderer::grab()
{
  RgbImage image;
  grab(image);
  const size_t row = static_cast<size_t>(image.width) * 3;
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom)
  {
    std::swap_ranges(image.pixels.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(top)),
                     image.pixels.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(top + 1)),
                     image.pixels.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(bottom)));
  }
  image.rows = RowOrder::TopDown;
  return image;
}

void OffscreenRenderer::writePng(const std::filesystem::path& path)
{
  RgbImage image;
  grab(image);
  writeRgbPng(path, image.pixels.data(), image.width, image.height);
}

} // namespace mien::render

namespace mien::render
{

void OffscreenRenderer::beginVideo(const std::filesystem::path& path, double fps)
{
  render();
  impl_->videoGrab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  impl_->videoGrab->SetInput(impl_->window);
  impl_->videoGrab->SetInputBufferTypeToRGB();
  impl_->videoGrab->ReadFrontBufferOff();
  impl_->video = vtkSmartPointer<vtkOggTheoraWriter>::New();
  impl_->video->SetInputConnection(impl_->videoGrab->GetOutputPort());
  impl_->video->SetFileName(path.c_str());
  impl_->video->SetRate(static_cast<int>(fps + 0.5));
  impl_->video->SetQuality(2);
  impl_->video->Start();
  if (impl_->video->GetError() != 0)
  {
    impl_->video = nullptr;
    throw std::runtime_error(path.string() + ": cannot start the video");
  }
}

void OffscreenRenderer::addVideoFrame()
{
  render();
  impl_->videoGrab->Modified();
  impl_->video->Write();
}

void OffscreenRenderer::endVideo()
{
  if (impl_->video)
  {
    impl_->video->End();
    impl_->video = nullptr;
    impl_->videoGrab = nullptr;
  }
}

} // namespace mien::render
