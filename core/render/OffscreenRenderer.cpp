#include "OffscreenRenderer.h"

#include <vtkImageData.h>
#include <vtkLightKit.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cerrno>
#include <cstring>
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
  auto lights = vtkSmartPointer<vtkLightKit>::New();
  lights->SetKeyLightIntensity(0.9);
  lights->SetKeyToFillRatio(2.5);
  lights->SetKeyToBackRatio(3.0);
  lights->AddLightsToRenderer(renderer);
}

struct OffscreenRenderer::Impl
{
  vtkSmartPointer<vtkRenderWindow> window = vtkSmartPointer<vtkRenderWindow>::New();
  vtkSmartPointer<vtkRenderer> renderer = vtkSmartPointer<vtkRenderer>::New();
};

OffscreenRenderer::OffscreenRenderer(int width, int height)
  : impl_(std::make_unique<Impl>())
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

void OffscreenRenderer::render()
{
  impl_->window->Render();
}

void OffscreenRenderer::writePng(const std::filesystem::path& path)
{
  render();
  auto grab = vtkSmartPointer<vtkWindowToImageFilter>::New();
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::filesystem::path temporary = dir / ("." + path.filename().string() + ".writing.png");
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(temporary.c_str());
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(temporary, ec))
  {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot write the image");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec)
  {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path.string() + ": cannot write the image: " + ec.message());
  }
}

} // namespace mien::render
