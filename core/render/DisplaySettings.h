#pragma once
// What the scene shows: the book's display switches (HEAD's edges, polygons, vertices, normals,
// comic, muscles, tags, face, left eye, right eye) as one value the views share.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mien::render
{

enum class DisplayMode
{
  Smooth,        // smooth shading
  Flat,          // flat triangles
  Wireframe,     // edges
  Points,        // vertices
  Comic,         // cel shading in flat bands with a dark silhouette
  WireframeXray, // see-through edges: unlit, faint, every edge front and back, density reads as brightness
};

struct DisplaySettings
{
  DisplayMode mode = DisplayMode::Smooth;
  bool showMuscles = false; // a glyph from tail to head per muscle, coloured by contraction
  bool showNormals = false; // a short line along the normal of every normalsEvery-th vertex
  // 1: every vertex's normal; N: one in N, spread evenly over the skin (render/NormalSample.h);
  // 0: automatic, about autoNormalCount normals whatever the mesh's density.
  int normalsEvery = 0;
  bool showTags = false; // a dot per tagged vertex, coloured by group and sized by weight
  bool showFace = true;
  bool showLeftEye = true;
  bool showRightEye = true;
  int subdivision = 0;                  // smooth display (the book's "patch"): Loop subdivision levels, 0 to 2
  bool showTexture = true;              // the base-colour texture, when the face has one (else its colours)
  std::vector<std::string> hiddenParts; // names of the skin's parts (Face::parts) not drawn

  bool operator==(const DisplaySettings&) const = default;
};

std::optional<DisplayMode> displayModeFromName(std::string_view name);
const char* displayModeName(DisplayMode mode);
// "smooth, flat, wireframe, wireframe-xray, points or comic": for help texts and messages.
std::string displayModeNames();

} // namespace mien::render
