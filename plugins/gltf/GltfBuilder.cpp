#include "gltf/GltfBuilder.h"

#include <algorithm>
#include <cstdint>

namespace mien::gltf
{

GltfBuilder::GltfBuilder()
{
  model_.asset.version = "2.0";
  model_.asset.generator = "Mien";
  model_.buffers.emplace_back();
}

void GltfBuilder::reserve(std::size_t bytes)
{
  model_.buffers[0].data.reserve(bytes);
}

int GltfBuilder::addView(const void* data, std::size_t bytes, int target)
{
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  // Every accessor's offset must be a multiple of its component size (4 at most here).
  buffer.resize((buffer.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* first = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), first, first + bytes);
  model_.bufferViews.push_back(std::move(view));
  return static_cast<int>(model_.bufferViews.size() - 1);
}

int GltfBuilder::addAccessor(int view, int componentType, int type, std::size_t count)
{
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = 0;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  model_.accessors.push_back(std::move(accessor));
  return static_cast<int>(model_.accessors.size() - 1);
}

int GltfBuilder::addVec3(const Eigen::Matrix3Xf& columns, bool bounds)
{
  // A Matrix3Xf is x y z per column, contiguous: glTF's VEC3 layout as it is.
  const int view =
    addView(columns.data(), sizeof(float) * static_cast<std::size_t>(columns.size()), TINYGLTF_TARGET_ARRAY_BUFFER);
  const int index =
    addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, static_cast<std::size_t>(columns.cols()));
  if (bounds && columns.cols() > 0)
  {
    const Eigen::Vector3f low = columns.rowwise().minCoeff();
    const Eigen::Vector3f high = columns.rowwise().maxCoeff();
    model_.accessors[static_cast<std::size_t>(index)].minValues = {low.x(), low.y(), low.z()};
    model_.accessors[static_cast<std::size_t>(index)].maxValues = {high.x(), high.y(), high.z()};
  }
  return index;
}

int GltfBuilder::addVec2(const Eigen::Matrix2Xf& columns)
{
  const int view =
    addView(columns.data(), sizeof(float) * static_cast<std::size_t>(columns.size()), TINYGLTF_TARGET_ARRAY_BUFFER);
  return addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, static_cast<std::size_t>(columns.cols()));
}

int GltfBuilder::addIndices(const Eigen::Matrix3Xi& corners, const std::vector<int>* triangles, int vertexCount)
{
  std::vector<std::uint32_t> indices;
  const auto take = [&](Eigen::Index t) {
    for (int c = 0; c < 3; ++c)
    {
      indices.push_back(static_cast<std::uint32_t>(corners(c, t)));
    }
  };
  if (triangles != nullptr)
  {
    indices.reserve(3 * triangles->size());
    for (const int t : *triangles)
    {
      take(t);
    }
  }
  else
  {
    indices.reserve(static_cast<std::size_t>(3 * corners.cols()));
    for (Eigen::Index t = 0; t < corners.cols(); ++t)
    {
      take(t);
    }
  }
  // 16-bit indices where they fit: the skin's index data halves. 65535 is excluded because it
  // is the primitive-restart value in some APIs, which the specification forbids as an index.
  if (vertexCount < 65535)
  {
    const std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
    const int view = addView(shorts.data(), 2 * shorts.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR, shorts.size());
  }
  const int view = addView(indices.data(), 4 * indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return addAccessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices.size());
}

int GltfBuilder::addScalars(const std::vector<float>& values, bool bounds)
{
  const int view = addView(values.data(), sizeof(float) * values.size(), 0);
  const int index = addAccessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, values.size());
  if (bounds && !values.empty())
  {
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    model_.accessors[static_cast<std::size_t>(index)].minValues = {*low};
    model_.accessors[static_cast<std::size_t>(index)].maxValues = {*high};
  }
  return index;
}

int GltfBuilder::addImage(const std::string& bytes, const std::string& mimeType, const std::string& name)
{
  tinygltf::Image image;
  image.name = name;
  image.mimeType = mimeType;
  // With a bufferView and no uri, tinygltf writes the image as it is (no decoding, no
  // re-encoding through stb).
  image.bufferView = addView(bytes.data(), bytes.size(), 0);
  model_.images.push_back(std::move(image));
  return static_cast<int>(model_.images.size() - 1);
}

} // namespace mien::gltf
