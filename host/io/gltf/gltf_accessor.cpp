#include "io/gltf/gltf_accessor.h"

#include <algorithm>
#include <cstring>

#include "core/errors.h"

namespace sdm::gltf {
namespace {

// An accessor without a bufferView is all zeros (plus sparse values), so its count is bounded by
// nothing in the file; this cap keeps a one-line JSON from asking for gigabytes.
constexpr std::size_t kMaxElementsWithoutBufferView = std::size_t(1) << 24;

struct Layout {
  const std::uint8_t* first = nullptr;  // first element; null when the accessor has no bufferView
  std::size_t stride = 0;
  std::size_t count = 0;
  int componentType = 0;
  int componentSize = 0;
  int components = 0;
  bool normalized = false;
};

int componentSizeOf(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;  // INT and DOUBLE exist in tinygltf but not in glTF 2.0
  }
}

int componentsOf(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;  // matrices: never a vertex attribute or index
  }
}

/// Whether `count` elements of `elementSize` bytes, `stride` apart, fit in `available` bytes.
bool fits(std::size_t count, std::size_t stride, std::size_t elementSize, std::size_t available) {
  return elementSize <= available && (count - 1) <= (available - elementSize) / stride;
}

const tinygltf::BufferView& checkedView(const tinygltf::Model& model, int index, const std::string& context) {
  if (index < 0 || std::size_t(index) >= model.bufferViews.size())
    throw InputError(context + "names bufferView " + std::to_string(index) + ", but there are " +
                     std::to_string(model.bufferViews.size()));
  const auto& view = model.bufferViews[std::size_t(index)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
    throw InputError(context + "bufferView " + std::to_string(index) + " names buffer " +
                     std::to_string(view.buffer) + ", but there are " + std::to_string(model.buffers.size()));
  const auto& buffer = model.buffers[std::size_t(view.buffer)];
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    throw InputError(context + "bufferView " + std::to_string(index) + " runs past the end of buffer " +
                     std::to_string(view.buffer));
  return view;
}

const std::uint8_t* viewBytes(const tinygltf::Model& model, const tinygltf::BufferView& view) {
  return model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset;
}

Layout locate(const tinygltf::Model& model, int index, const std::string& context) {
  if (index < 0 || std::size_t(index) >= model.accessors.size())
    throw InputError(context + "accessor " + std::to_string(index) + " does not exist (there are " +
                     std::to_string(model.accessors.size()) + ")");
  const auto& accessor = model.accessors[std::size_t(index)];
  const std::string name = "accessor " + std::to_string(index);
  Layout layout;
  layout.componentType = accessor.componentType;
  layout.componentSize = componentSizeOf(accessor.componentType);
  layout.components = componentsOf(accessor.type);
  layout.normalized = accessor.normalized;
  layout.count = accessor.count;
  if (layout.componentSize == 0)
    throw InputError(context + name + " has componentType " + std::to_string(accessor.componentType) +
                     ", which glTF 2.0 does not allow");
  if (layout.components == 0) throw InputError(context + name + " is a matrix, not a scalar or vector");
  if (layout.count == 0) throw InputError(context + name + " has count 0");
  const std::size_t elementSize = std::size_t(layout.componentSize) * std::size_t(layout.components);

  if (accessor.bufferView < 0) {
    if (layout.count > kMaxElementsWithoutBufferView)
      throw InputError(context + name + " has no bufferView but a count of " + std::to_string(layout.count) +
                       " elements; refusing to allocate that many zeros");
    layout.stride = elementSize;
    return layout;
  }
  const auto& view = checkedView(model, accessor.bufferView, context + name + " ");
  layout.stride = view.byteStride != 0 ? view.byteStride : elementSize;
  if (layout.stride < elementSize)
    throw InputError(context + "bufferView " + std::to_string(accessor.bufferView) + " has byteStride " +
                     std::to_string(view.byteStride) + ", smaller than the " + std::to_string(elementSize) +
                     "-byte elements of " + name);
  if (accessor.byteOffset > view.byteLength ||
      !fits(layout.count, layout.stride, elementSize, view.byteLength - accessor.byteOffset))
    throw InputError(context + name + " (" + std::to_string(layout.count) + " elements from byte " +
                     std::to_string(accessor.byteOffset) + ", stride " + std::to_string(layout.stride) +
                     ") runs past the end of bufferView " + std::to_string(accessor.bufferView) + " (" +
                     std::to_string(view.byteLength) + " bytes)");
  layout.first = viewBytes(model, view) + accessor.byteOffset;
  return layout;
}

template <class T>
T load(const std::uint8_t* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  return value;
}

float decodeComponent(const std::uint8_t* bytes, int componentType, bool normalized) {
  // The glTF 2.0 spec's normalized-integer conversions (also used by KHR_mesh_quantization).
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load<std::int8_t>(bytes);
      return float(normalized ? std::max(v / 127.0, -1.0) : v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load<std::uint8_t>(bytes);
      return float(normalized ? v / 255.0 : v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load<std::int16_t>(bytes);
      return float(normalized ? std::max(v / 32767.0, -1.0) : v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load<std::uint16_t>(bytes);
      return float(normalized ? v / 65535.0 : v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      const double v = load<std::uint32_t>(bytes);
      return float(normalized ? v / 4294967295.0 : v);
    }
    default:
      return load<float>(bytes);
  }
}

std::uint32_t decodeIndex(const std::uint8_t* bytes, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return load<std::uint8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return load<std::uint16_t>(bytes);
    default:
      return load<std::uint32_t>(bytes);
  }
}

/// Reads all elements with `decode(componentBytes)`, then applies the accessor's sparse part.
template <class Out, class Decode>
std::vector<Out> gather(const tinygltf::Model& model, int index, const Layout& layout,
                        const std::string& context, Decode decode) {
  const std::size_t components = std::size_t(layout.components);
  const std::size_t componentSize = std::size_t(layout.componentSize);
  std::vector<Out> values(layout.count * components, Out(0));
  if (layout.first != nullptr) {
    for (std::size_t i = 0; i < layout.count; ++i) {
      const std::uint8_t* element = layout.first + i * layout.stride;
      for (std::size_t c = 0; c < components; ++c)
        values[i * components + c] = decode(element + c * componentSize);
    }
  }

  const auto& sparse = model.accessors[std::size_t(index)].sparse;
  if (!sparse.isSparse) return values;
  const std::string name = "accessor " + std::to_string(index) + " (sparse) ";
  if (sparse.count <= 0 || std::size_t(sparse.count) > layout.count)
    throw InputError(context + name + "has count " + std::to_string(sparse.count) + " for " +
                     std::to_string(layout.count) + " elements");
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    throw InputError(context + name + "indices must be unsigned byte, short or int");
  const std::size_t count = std::size_t(sparse.count);
  const std::size_t indexSize = std::size_t(componentSizeOf(indexType));
  const std::size_t elementSize = components * componentSize;
  const auto& indexView = checkedView(model, sparse.indices.bufferView, context + name + "indices ");
  const auto& valueView = checkedView(model, sparse.values.bufferView, context + name + "values ");
  if (sparse.indices.byteOffset < 0 || std::size_t(sparse.indices.byteOffset) > indexView.byteLength ||
      !fits(count, indexSize, indexSize, indexView.byteLength - std::size_t(sparse.indices.byteOffset)))
    throw InputError(context + name + "indices run past the end of bufferView " +
                     std::to_string(sparse.indices.bufferView));
  if (sparse.values.byteOffset < 0 || std::size_t(sparse.values.byteOffset) > valueView.byteLength ||
      !fits(count, elementSize, elementSize, valueView.byteLength - std::size_t(sparse.values.byteOffset)))
    throw InputError(context + name + "values run past the end of bufferView " +
                     std::to_string(sparse.values.bufferView));
  const std::uint8_t* indices = viewBytes(model, indexView) + sparse.indices.byteOffset;
  const std::uint8_t* replacements = viewBytes(model, valueView) + sparse.values.byteOffset;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t target = decodeIndex(indices + k * indexSize, indexType);
    if (target >= layout.count)
      throw InputError(context + name + "substitutes element " + std::to_string(target) + " of " +
                       std::to_string(layout.count));
    for (std::size_t c = 0; c < components; ++c)
      values[target * components + c] = decode(replacements + k * elementSize + c * componentSize);
  }
  return values;
}

}  // namespace

std::size_t boundedCount(const tinygltf::Model& model, int index) {
  if (index < 0 || std::size_t(index) >= model.accessors.size()) return 0;
  const auto& accessor = model.accessors[std::size_t(index)];
  if (accessor.bufferView < 0) return std::min(accessor.count, kMaxElementsWithoutBufferView);
  if (std::size_t(accessor.bufferView) >= model.bufferViews.size()) return 0;
  const auto& view = model.bufferViews[std::size_t(accessor.bufferView)];
  // Every element takes at least one byte of the view (a stride, or its own size).
  return std::min(accessor.count, view.byteLength);
}

AccessorValues readFloatAccessor(const tinygltf::Model& model, int index, const std::string& where,
                                 const std::string& label) {
  const std::string context = label + ": " + where + ": ";
  const Layout layout = locate(model, index, context);
  AccessorValues result;
  result.components = layout.components;
  result.count = layout.count;
  result.values = gather<float>(model, index, layout, context, [&](const std::uint8_t* bytes) {
    return decodeComponent(bytes, layout.componentType, layout.normalized);
  });
  return result;
}

std::vector<std::uint32_t> readIndexAccessor(const tinygltf::Model& model, int index,
                                             const std::string& where, const std::string& label) {
  const std::string context = label + ": " + where + ": ";
  const Layout layout = locate(model, index, context);
  const bool unsignedInteger = layout.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                               layout.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                               layout.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (layout.components != 1 || !unsignedInteger)
    throw InputError(context + "index accessor " + std::to_string(index) +
                     " must be SCALAR unsigned byte, short or int");
  return gather<std::uint32_t>(model, index, layout, context, [&](const std::uint8_t* bytes) {
    return decodeIndex(bytes, layout.componentType);
  });
}

}  // namespace sdm::gltf
