#include "scenes/gltf_accessor.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace candela {
namespace {

// 2^24 elements: 512 MiB of values at most (VEC4 of doubles).
constexpr std::size_t kMaxElementsWithoutBufferView = std::size_t(1) << 24;

std::string at(const char* array, std::size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

template <class T>
T load_as(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// An integer component; normalised as glTF 2.0 section 3.11 defines: c / max
// for unsigned types, max(c / max, -1) for signed ones.
template <class T>
double integer(const unsigned char* p, bool normalized) {
  const double v = load_as<T>(p);
  if (!normalized) return v;
  constexpr double max = static_cast<double>(std::numeric_limits<T>::max());
  return std::is_signed_v<T> ? std::max(v / max, -1.0) : v / max;
}

double component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load_as<float>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: return integer<std::int8_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return integer<std::uint8_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return integer<std::int16_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return integer<std::uint16_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_INT: return integer<std::int32_t>(p, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return integer<std::uint32_t>(p, normalized);
    default: return 0.0;
  }
}

bool is_unsigned_integer(int component_type) {
  return component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

const char* type_name(int components) {
  static const char* names[] = {"SCALAR", "VEC2", "VEC3", "VEC4"};
  return components >= 1 && components <= 4 ? names[components - 1] : "?";
}

// A run of `count` elements of `element` bytes, `stride` apart, from byte
// `offset` of one buffer view: where it starts in memory, every byte checked.
class ViewReader {
 public:
  ViewReader(const tinygltf::Model& model, const std::string& where) : model_(model), where_(where) {}

  const unsigned char* locate(int view_index, std::size_t offset, std::size_t count, std::size_t element,
                              std::size_t stride, const std::string& what) const {
    if (view_index < 0 || static_cast<std::size_t>(view_index) >= model_.bufferViews.size())
      fail("bufferView " + std::to_string(view_index) + " is out of range (the file has " +
           std::to_string(model_.bufferViews.size()) + " buffer views)");
    const auto v = static_cast<std::size_t>(view_index);
    const tinygltf::BufferView& view = model_.bufferViews[v];
    const std::string vw = at("bufferViews", v);
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      fail(vw + " names buffer " + std::to_string(view.buffer) + ", which is out of range (the file has " +
           std::to_string(model_.buffers.size()) + " buffers)");
    const tinygltf::Buffer& buffer = model_.buffers[static_cast<std::size_t>(view.buffer)];
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
      fail(vw + " (bytes " + std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
           ") lies beyond its buffer (" + std::to_string(buffer.data.size()) + " bytes)");
    if (count == 0) return nullptr;
    if (offset > view.byteLength)
      fail("byteOffset " + std::to_string(offset) + " lies beyond the " + std::to_string(view.byteLength) + " bytes of " + vw);
    const std::size_t need = stride * (count - 1) + element;  // count <= 2^31, stride <= 252: no overflow
    if (need > view.byteLength - offset)
      fail(what + " from byte " + std::to_string(offset) + " need " + std::to_string(offset + need) +
           " bytes, beyond the " + std::to_string(view.byteLength) + " of " + vw);
    return buffer.data.data() + view.byteOffset + offset;
  }

  // The stride of data glTF requires tightly packed (indices, sparse data).
  std::size_t packed_stride(int view_index, std::size_t element, const char* what) const {
    if (view_index >= 0 && static_cast<std::size_t>(view_index) < model_.bufferViews.size()) {
      const std::size_t s = model_.bufferViews[static_cast<std::size_t>(view_index)].byteStride;
      if (s != 0 && s != element)
        fail(std::string("expected ") + what + " tightly packed (no byteStride), but " +
             at("bufferViews", static_cast<std::size_t>(view_index)) + " has byteStride " + std::to_string(s) +
             " for elements of " + std::to_string(element) + " bytes");
    }
    return element;
  }

  [[noreturn]] void fail(const std::string& what) const { throw GltfAccessorError(where_, what); }

 private:
  const tinygltf::Model& model_;
  std::string where_;
};

// Replaces the elements sparse.indices names by those of sparse.values.
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, const std::string& aw, std::size_t components,
                  std::size_t component_size, std::vector<double>& out) {
  const auto& sparse = a.sparse;
  if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > a.count)
    throw GltfAccessorError(aw + ".sparse", "expected a count from 1 to the accessor's count " + std::to_string(a.count) +
                                                ", got " + std::to_string(sparse.count));
  const auto n = static_cast<std::size_t>(sparse.count);

  const ViewReader indices(model, aw + ".sparse.indices");
  const int it = sparse.indices.componentType;
  if (!is_unsigned_integer(it))
    indices.fail("expected the componentType UNSIGNED_BYTE (5121), UNSIGNED_SHORT (5123) or UNSIGNED_INT (5125), got " +
                 std::to_string(it));
  if (sparse.indices.byteOffset < 0) indices.fail("expected a byteOffset >= 0, got " + std::to_string(sparse.indices.byteOffset));
  const auto index_size = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(it)));
  const std::size_t index_stride = indices.packed_stride(sparse.indices.bufferView, index_size, "sparse indices");
  const unsigned char* index_data =
      indices.locate(sparse.indices.bufferView, static_cast<std::size_t>(sparse.indices.byteOffset), n, index_size,
                     index_stride, std::to_string(n) + " sparse indices");

  const ViewReader values(model, aw + ".sparse.values");
  if (sparse.values.byteOffset < 0) values.fail("expected a byteOffset >= 0, got " + std::to_string(sparse.values.byteOffset));
  const std::size_t element = components * component_size;
  const std::size_t value_stride = values.packed_stride(sparse.values.bufferView, element, "sparse values");
  const unsigned char* value_data = values.locate(sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset),
                                                  n, element, value_stride, std::to_string(n) + " sparse values");

  std::size_t previous = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto target = static_cast<std::size_t>(component(index_data + k * index_stride, it, false));
    if (target >= a.count)
      indices.fail("index " + std::to_string(target) + " (element " + std::to_string(k) +
                   ") is not below the accessor's count " + std::to_string(a.count));
    if (k > 0 && target <= previous)
      indices.fail("expected strictly increasing indices, got " + std::to_string(previous) + " (element " +
                   std::to_string(k - 1) + ") then " + std::to_string(target) + " (element " + std::to_string(k) + ")");
    previous = target;
    for (std::size_t c = 0; c < components; ++c)
      out[target * components + c] =
          component(value_data + k * value_stride + c * component_size, a.componentType, a.normalized);
  }
}

}  // namespace

GltfAccessorValues read_gltf_accessor(const tinygltf::Model& model, int index, int expected_type, GltfAccessorUse use) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw GltfAccessorError("", "accessor " + std::to_string(index) + " is out of range (the file has " +
                                    std::to_string(model.accessors.size()) + " accessors)");
  const std::string aw = at("accessors", static_cast<std::size_t>(index));
  const ViewReader base(model, aw);
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  const int expected_components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(expected_type));
  if (a.type != expected_type)
    base.fail(std::string("expected an accessor of type ") + type_name(expected_components) + ", got " +
              type_name(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type))));
  const int component_size_int = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
  if (component_size_int <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
    base.fail("unknown component type " + std::to_string(a.componentType));
  if (use == GltfAccessorUse::indices) {
    if (!is_unsigned_integer(a.componentType))
      base.fail("expected indices of an unsigned integer component type, got component type " +
                std::to_string(a.componentType));
    if (a.normalized) base.fail("expected indices that are not normalized");
  }
  if (a.count > (std::size_t(1) << 31)) base.fail("count " + std::to_string(a.count) + " is too large");

  GltfAccessorValues result;
  result.count = a.count;
  result.components = static_cast<std::size_t>(expected_components);
  const std::size_t n = result.components;
  const auto component_size = static_cast<std::size_t>(component_size_int);
  const std::size_t element = n * component_size;
  if (a.bufferView < 0) {  // zeros (glTF 2.0 section 3.6.2.3), then any sparse values
    // No data in the file stands behind such an accessor, so its count alone
    // would decide the allocation: a malformed count must not take gigabytes.
    if (a.count > kMaxElementsWithoutBufferView)
      base.fail("count " + std::to_string(a.count) + " is too large for an accessor without a bufferView (at most " +
                std::to_string(kMaxElementsWithoutBufferView) + " elements)");
    result.values.assign(a.count * n, 0.0);
  } else {
    std::size_t stride = element;
    if (use == GltfAccessorUse::indices) {
      stride = base.packed_stride(a.bufferView, element, "indices");
    } else if (static_cast<std::size_t>(a.bufferView) < model.bufferViews.size()) {
      const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
      const std::string vw = at("bufferViews", static_cast<std::size_t>(a.bufferView));
      if (view.byteStride != 0) {
        stride = view.byteStride;
        if (stride % component_size != 0 || stride < element)
          base.fail("expected a byteStride that is a multiple of the component size " + std::to_string(component_size) +
                    " and at least the element size " + std::to_string(element) + ", but " + vw + " has byteStride " +
                    std::to_string(stride));
      }
    }
    const unsigned char* data =
        base.locate(a.bufferView, a.byteOffset, a.count, element, stride, std::to_string(a.count) + " elements");
    result.values.assign(a.count * n, 0.0);  // after locate(): the buffer holds every element
    for (std::size_t e = 0; e < a.count; ++e)
      for (std::size_t c = 0; c < n; ++c)
        result.values[e * n + c] = component(data + e * stride + c * component_size, a.componentType, a.normalized);
  }
  if (a.sparse.isSparse) apply_sparse(model, a, aw, n, component_size, result.values);
  return result;
}

}  // namespace candela
