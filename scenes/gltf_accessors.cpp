#include "scenes/gltf_accessors.h"

#include <algorithm>
#include <cstring>

#include "scenes/scene_limits.h"

namespace xs::scenes::gltf {
namespace {

std::string Str(uint64_t value) { return std::to_string(value); }
std::string Str(int value) { return std::to_string(value); }

int ComponentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

// glTF's six component types; tinygltf also lets INT (5124) and DOUBLE (5130) through, which glTF forbids.
std::size_t ComponentBytes(int component_type) {
  switch (component_type) {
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
      return 0;
  }
}

// glTF 2.0 spec section 3.11 "Animations" table of normalized integer -> float: c / (2^n - 1) for unsigned,
// max(c / (2^(n-1) - 1), -1) for signed, each one correctly rounded float division.
float ReadComponent(const uint8_t* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<int8_t>(p[0]);
      return normalized ? std::max(static_cast<float>(v) / 127.0f, -1.0f) : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return normalized ? static_cast<float>(p[0]) / 255.0f : static_cast<float>(p[0]);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(static_cast<float>(v) / 32767.0f, -1.0f) : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? static_cast<float>(v) / 65535.0f : static_cast<float>(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<float>(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

uint32_t ReadIndex(const uint8_t* p, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

bool IsIndexComponentType(int component_type) {
  return component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

}  // namespace

core::Expected<std::span<const uint8_t>> ViewBytes(const tinygltf::Model& model, int view_index,
                                                   const std::string& what) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size()) {
    return core::MakeError(what + ": bufferView " + Str(view_index) + " out of range (" +
                           Str(uint64_t{model.bufferViews.size()}) + " bufferViews)");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return core::MakeError(what + ": bufferView " + Str(view_index) + ": buffer " + Str(view.buffer) +
                           " out of range (" + Str(uint64_t{model.buffers.size()}) + " buffers)");
  }
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    return core::MakeError(what + ": bufferView " + Str(view_index) + " (bytes " +
                           Str(uint64_t{view.byteOffset}) + " + " + Str(uint64_t{view.byteLength}) +
                           ") exceeds buffer " + Str(view.buffer) + " of " + Str(uint64_t{data.size()}) +
                           " bytes");
  }
  return std::span<const uint8_t>(data.data() + view.byteOffset, view.byteLength);
}

core::Expected<AccessorView> ViewAccessor(const tinygltf::Model& model, int accessor_index,
                                          const std::string& what) {
  if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model.accessors.size()) {
    return core::MakeError(what + ": accessor " + Str(accessor_index) + " out of range (" +
                           Str(uint64_t{model.accessors.size()}) + " accessors)");
  }
  const std::string where = what + " (accessor " + Str(accessor_index) + ")";
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(accessor_index)];
  AccessorView view;
  view.accessor = &accessor;
  view.components = static_cast<std::size_t>(ComponentCount(accessor.type));
  const std::size_t component_bytes = ComponentBytes(accessor.componentType);
  if (view.components == 0) return core::MakeError(where + ": unknown type " + Str(accessor.type));
  if (component_bytes == 0) {
    return core::MakeError(where + ": componentType " + Str(accessor.componentType) +
                           " is not a glTF component type");
  }
  if (accessor.count > kMaxAccessorElements) {
    return core::MakeError(where + ": count " + Str(uint64_t{accessor.count}) + " exceeds the limit of " +
                           Str(kMaxAccessorElements));
  }
  view.count = accessor.count;
  view.element_bytes = view.components * component_bytes;
  view.stride = view.element_bytes;
  if (accessor.bufferView < 0) return view;  // all zeros, possibly overridden by sparse values

  core::Expected<std::span<const uint8_t>> bytes = ViewBytes(model, accessor.bufferView, where);
  if (!bytes) return bytes.error();
  const tinygltf::BufferView& buffer_view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  if (buffer_view.byteStride != 0) {
    if (buffer_view.byteStride < view.element_bytes) {
      return core::MakeError(where + ": byteStride " + Str(uint64_t{buffer_view.byteStride}) +
                             " is smaller than the element (" + Str(uint64_t{view.element_bytes}) +
                             " bytes)");
    }
    if (buffer_view.byteStride > (std::size_t{1} << 31)) {
      return core::MakeError(where + ": byteStride " + Str(uint64_t{buffer_view.byteStride}) +
                             " is too large");
    }
    view.stride = buffer_view.byteStride;
  }
  if (accessor.byteOffset > bytes->size()) {
    return core::MakeError(where + ": byteOffset " + Str(uint64_t{accessor.byteOffset}) +
                           " is past the end of bufferView " + Str(accessor.bufferView) + " (" +
                           Str(uint64_t{bytes->size()}) + " bytes)");
  }
  if (view.count > 0) {
    const uint64_t needed =
        uint64_t{accessor.byteOffset} + uint64_t{view.stride} * (view.count - 1) + view.element_bytes;
    if (needed > bytes->size()) {
      return core::MakeError(where + ": " + Str(uint64_t{view.count}) + " elements need " + Str(needed) +
                             " bytes of bufferView " + Str(accessor.bufferView) + ", which has " +
                             Str(uint64_t{bytes->size()}));
    }
  }
  view.base = bytes->data() + accessor.byteOffset;
  return view;
}

namespace {

// Calls write(element_index, element_bytes) for every stored element, then for every sparse substitute.
template <typename Write>
core::Status VisitElements(const tinygltf::Model& model, const AccessorView& view, int accessor_index,
                           const std::string& what, Write write) {
  if (view.base != nullptr) {
    for (std::size_t i = 0; i < view.count; ++i) write(i, view.base + i * view.stride);
  }
  const tinygltf::Accessor& accessor = *view.accessor;
  if (!accessor.sparse.isSparse) return core::OkStatus();
  const std::string where = what + " (accessor " + Str(accessor_index) + ", sparse)";
  const auto& sparse = accessor.sparse;
  if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > view.count) {
    return core::MakeError(where + ": count " + Str(sparse.count) + " not in 1.." +
                           Str(uint64_t{view.count}));
  }
  const auto count = static_cast<std::size_t>(sparse.count);
  if (!IsIndexComponentType(sparse.indices.componentType)) {
    return core::MakeError(where + ": indices componentType " + Str(sparse.indices.componentType) +
                           " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  const std::size_t index_bytes = ComponentBytes(sparse.indices.componentType);
  core::Expected<std::span<const uint8_t>> indices =
      ViewBytes(model, sparse.indices.bufferView, where + " indices");
  if (!indices) return indices.error();
  core::Expected<std::span<const uint8_t>> values =
      ViewBytes(model, sparse.values.bufferView, where + " values");
  if (!values) return values.error();
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) {
    return core::MakeError(where + ": negative byteOffset");
  }
  const auto index_offset = static_cast<uint64_t>(sparse.indices.byteOffset);
  const auto value_offset = static_cast<uint64_t>(sparse.values.byteOffset);
  if (index_offset + uint64_t{count} * index_bytes > indices->size()) {
    return core::MakeError(where + ": " + Str(uint64_t{count}) + " indices run past the end of bufferView " +
                           Str(sparse.indices.bufferView));
  }
  if (value_offset + uint64_t{count} * view.element_bytes > values->size()) {
    return core::MakeError(where + ": " + Str(uint64_t{count}) + " values run past the end of bufferView " +
                           Str(sparse.values.bufferView));
  }
  for (std::size_t k = 0; k < count; ++k) {
    const uint32_t target =
        ReadIndex(indices->data() + index_offset + k * index_bytes, sparse.indices.componentType);
    if (target >= view.count) {
      return core::MakeError(where + ": index " + Str(uint64_t{target}) + " out of range of " +
                             Str(uint64_t{view.count}) + " elements");
    }
    write(target, values->data() + value_offset + k * view.element_bytes);
  }
  return core::OkStatus();
}

}  // namespace

core::Expected<std::vector<float>> ReadFloats(const tinygltf::Model& model, int accessor_index,
                                              const std::string& what, const AttributeRule& rule,
                                              std::size_t& components) {
  core::Expected<AccessorView> view = ViewAccessor(model, accessor_index, what);
  if (!view) return view.error();
  const tinygltf::Accessor& accessor = *view->accessor;
  const std::string where = what + " (accessor " + Str(accessor_index) + ")";
  if (std::find(rule.types.begin(), rule.types.end(), accessor.type) == rule.types.end()) {
    return core::MakeError(where + ": has " + Str(uint64_t{view->components}) +
                           " components, which glTF does not allow here");
  }
  const int type = accessor.componentType;
  const bool is_unsigned_small =
      type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  const bool is_signed_small = type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_SHORT;
  const bool allowed = type == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                       (accessor.normalized && is_unsigned_small && rule.normalized_unsigned_ok) ||
                       (accessor.normalized && is_signed_small && rule.normalized_signed_ok) ||
                       (!accessor.normalized && (is_unsigned_small || is_signed_small) && rule.integer_ok);
  if (!allowed) {
    std::string expected = " must be FLOAT";
    if (rule.normalized_unsigned_ok || rule.normalized_signed_ok) {
      expected += " or normalized ";
      if (rule.normalized_unsigned_ok) expected += "UNSIGNED_BYTE/UNSIGNED_SHORT";
      if (rule.normalized_unsigned_ok && rule.normalized_signed_ok) expected += "/";
      if (rule.normalized_signed_ok) expected += "BYTE/SHORT";
    }
    if (rule.integer_ok) expected += " or BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT";
    return core::MakeError(where + ": componentType " + Str(type) +
                           (accessor.normalized ? " (normalized)" : "") + expected);
  }
  components = view->components;
  const std::size_t component_bytes = ComponentBytes(type);
  std::vector<float> values(view->count * components, 0.0f);
  core::Status status =
      VisitElements(model, *view, accessor_index, what, [&](std::size_t i, const uint8_t* element) {
        for (std::size_t c = 0; c < components; ++c) {
          values[i * components + c] =
              ReadComponent(element + c * component_bytes, type, accessor.normalized);
        }
      });
  if (!status) return status.error();
  return values;
}

core::Expected<std::vector<uint32_t>> ReadIndices(const tinygltf::Model& model, int accessor_index,
                                                  const std::string& what) {
  core::Expected<AccessorView> view = ViewAccessor(model, accessor_index, what);
  if (!view) return view.error();
  const tinygltf::Accessor& accessor = *view->accessor;
  const std::string where = what + " (accessor " + Str(accessor_index) + ")";
  if (accessor.type != TINYGLTF_TYPE_SCALAR) return core::MakeError(where + ": indices must be SCALAR");
  if (!IsIndexComponentType(accessor.componentType)) {
    return core::MakeError(where + ": index componentType " + Str(accessor.componentType) +
                           " is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  std::vector<uint32_t> indices(view->count, 0u);
  core::Status status =
      VisitElements(model, *view, accessor_index, what, [&](std::size_t i, const uint8_t* element) {
        indices[i] = ReadIndex(element, accessor.componentType);
      });
  if (!status) return status.error();
  return indices;
}

}  // namespace xs::scenes::gltf
