#pragma once
// One offscreen render window, reused for every image of a batch (creating the OpenGL context
// is the slow part). Needs an X server (run under xvfb-run where there is none): Debian's VTK
// has neither OSMesa nor EGL.

#include "render/PngWriter.h"

#include <filesystem>
#include <memory>
#include <vector>

class vtkRenderer;

namespace mien::render
{

// 8-bit RGB pixels.
struct RgbImage
{
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels;
  RowOrder rows = RowOrder::TopDown;
};

class OffscreenRenderer
{
public:
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // The scene's renderer: a soft background gradient and a three-point light kit.
  vtkRenderer* renderer();
  // Splits the window into `columns` x `rows` tiles, each with its own renderer set up like
  // renderer() (which becomes the first). Returned in reading order: left to right, top down.
  std::vector<vtkRenderer*> tile(int columns, int rows);
  void render();
  // Renders and waits until the frame is drawn (OpenGL may still be drawing when render()
  // returns; reading the pixels back waits the same way).
  void renderToCompletion();
  // Renders and writes the frame as an RGB PNG (atomically). Throws std::runtime_error naming
  // the file when it cannot be written.
  void writePng(const std::filesystem::path& path);
  // Renders and returns the frame, top row first (for thumbnails drawn by the application).
  RgbImage grab();
  // Renders and reads the frame into `image` as OpenGL holds it (bottom up), reusing its memory:
  // a batch that passes the same images round allocates nothing per frame.
  void grab(RgbImage& image);

  // A video of frames rendered in this window: begin, then one addFrame() per frame (after the
  // scene changed), then end. Ogg Theora (.ogv) through VTK's movie writer.
  void beginVideo(const std::filesystem::path& path, double fps);
  void addVideoFrame();
  void endVideo();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Sets up a renderer the way every Mien view looks: background gradient and lights.
void setUpLook(vtkRenderer* renderer);

} // namespace mien::render
