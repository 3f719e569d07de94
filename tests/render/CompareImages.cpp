// mien_compare_images BASELINE ACTUAL THRESHOLD DIFFERENCE_OUT
// Compares two PNGs with vtkImageDifference (RGB, thresholded error: per-pixel differences
// below VTK's small tolerance are ignored, the rest averaged). Exit 0 when the error is at most
// THRESHOLD; otherwise writes the difference image and exits 1. Prints the error either way.

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkImageExtractComponents.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace
{
vtkSmartPointer<vtkImageExtractComponents> readRgb(const char* path)
{
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetFileName(path);
  auto rgb = vtkSmartPointer<vtkImageExtractComponents>::New();
  rgb->SetInputConnection(reader->GetOutputPort());
  rgb->SetComponents(0, 1, 2);
  rgb->Update();
  return rgb;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 5)
  {
    std::fprintf(stderr, "usage: mien_compare_images BASELINE ACTUAL THRESHOLD DIFFERENCE_OUT\n");
    return 2;
  }
  for (const char* path : {argv[1], argv[2]})
  {
    if (!std::filesystem::is_regular_file(path))
    {
      std::fprintf(stderr, "%s: no such image\n", path);
      return 2;
    }
  }
  auto baseline = readRgb(argv[1]);
  auto actual = readRgb(argv[2]);
  int a[3], b[3];
  baseline->GetOutput()->GetDimensions(a);
  actual->GetOutput()->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1])
  {
    std::fprintf(stderr, "size differs: baseline %dx%d, actual %dx%d\n", a[0], a[1], b[0], b[1]);
    return 1;
  }
  auto difference = vtkSmartPointer<vtkImageDifference>::New();
  difference->SetInputConnection(actual->GetOutputPort());
  difference->SetImageConnection(baseline->GetOutputPort());
  difference->Update();
  const double error = difference->GetThresholdedError();
  const double threshold = std::atof(argv[3]);
  std::printf("thresholded error %.4f (threshold %.4f)\n", error, threshold);
  if (error <= threshold)
  {
    return 0;
  }
  auto writer = vtkSmartPointer<vtkPNGWriter>::New();
  writer->SetInputConnection(difference->GetOutputPort());
  writer->SetFileName(argv[4]);
  writer->Write();
  return 1;
}
