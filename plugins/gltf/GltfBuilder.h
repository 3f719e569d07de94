#pragma once
// A tinygltf::Model filled one accessor at a time, all data in one buffer. What the Khronos
// validator wants (docs: PLATFORM.md) is done here once: min/max on POSITION and animation time
// accessors, bufferView.target on vertex and index views only, views 4-byte aligned.

#include <Eigen/Core>
#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace mien::gltf
{

class GltfBuilder
{
public:
  GltfBuilder();
  // The buffer's expected size, so that a face's tens of megabytes are not copied as it grows.
  void reserve(std::size_t bytes);

  // 3 floats per column (positions, normals, deltas, colours): a vertex attribute. `bounds`:
  // with min/max (required on POSITION, base and targets).
  int addVec3(const Eigen::Matrix3Xf& columns, bool bounds);
  int addVec2(const Eigen::Matrix2Xf& columns); // TEXCOORD_0
  // Triangle corners as indices; `triangles` lists which columns (all of them when null).
  int addIndices(const Eigen::Matrix3Xi& corners, const std::vector<int>* triangles, int vertexCount);
  // Animation data (no bufferView target): times get min/max, weights not.
  int addScalars(const std::vector<float>& values, bool bounds);
  // An image's encoded bytes (PNG/JPEG), in the buffer: returns the image's index.
  int addImage(const std::string& bytes, const std::string& mimeType, const std::string& name);

  tinygltf::Model& model() { return model_; }
  std::size_t bufferBytes() const { return model_.buffers[0].data.size(); }

private:
  int addView(const void* data, std::size_t bytes, int target);
  int addAccessor(int view, int componentType, int type, std::size_t count);

  tinygltf::Model model_;
};

} // namespace mien::gltf
