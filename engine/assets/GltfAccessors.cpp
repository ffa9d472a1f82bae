#include "GltfAccessors.h"

#include <algorithm>
#include <cstring>

#include "GltfTinygltf.h"

#include "core/InputLimits.h"

namespace td::gltf {

namespace {

int componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT (5124) and DOUBLE are not glTF 2.0 accessor types
  }
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;  // matrices are never vertex attributes or indices
  }
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return std::to_string(type);
  }
}

// offset + (count - 1) * stride + element, false where it overflows size_t.
bool span(size_t offset, size_t count, size_t stride, size_t element, size_t& end) {
  if (count == 0) {
    end = offset;
    return true;
  }
  size_t steps = 0;
  return !__builtin_mul_overflow(count - 1, stride, &steps) &&
         !__builtin_add_overflow(offset, steps, &end) &&
         !__builtin_add_overflow(end, element, &end);
}

float decode(const uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? float(double(v) / 4294967295.0) : float(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

uint32_t decodeIndex(const uint8_t* p, int componentType) {
  if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
  if (componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

bool isIndexType(int componentType) {
  return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

// Where an accessor's (or a sparse part's) elements lie: `count` elements of `element` bytes,
// `stride` apart, from `data`. Checked against the bufferView before anything is read.
struct Elements {
  const uint8_t* data = nullptr;
  size_t stride = 0;
};

bool locate(const tinygltf::Model& model, const std::string& where, int bufferView,
            size_t byteOffset, size_t count, size_t element, bool strided, Elements& out,
            std::string& why) {
  const uint8_t* data = nullptr;
  size_t size = 0;
  if (!bufferViewBytes(model, bufferView, data, size, why)) {
    why = where + ": bufferView " + std::to_string(bufferView) + ": " + why;
    return false;
  }
  size_t stride = element;
  if (strided) {
    const size_t declared = model.bufferViews[size_t(bufferView)].byteStride;
    if (declared != 0) {
      if (declared < element) {
        why = "/bufferViews/" + std::to_string(bufferView) + ": byteStride " +
              std::to_string(declared) + " is smaller than the element of " + where + " (" +
              std::to_string(element) + " bytes)";
        return false;
      }
      stride = declared;
    }
  }
  size_t end = 0;
  if (!span(byteOffset, count, stride, element, end) || end > size) {
    why = where + ": count " + std::to_string(count) + " exceeds its bufferView (byteLength " +
          std::to_string(size) + ", byteOffset " + std::to_string(byteOffset) + ", stride " +
          std::to_string(stride) + ")";
    return false;
  }
  out.data = data + byteOffset;
  out.stride = stride;
  return true;
}

// The checks every accessor read shares; `element` gets the bytes of one element.
bool checkAccessor(const tinygltf::Model& model, int index, const tinygltf::Accessor*& acc,
                   size_t& element, std::string& why) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    why = "accessor " + std::to_string(index) + " does not exist (the file has " +
          std::to_string(model.accessors.size()) + ")";
    return false;
  }
  acc = &model.accessors[size_t(index)];
  const int bytes = componentBytes(acc->componentType);
  if (bytes == 0) {
    why = accessorPointer(index) + ": componentType " + std::to_string(acc->componentType) +
          " is not a glTF 2.0 component type";
    return false;
  }
  const int components = typeComponents(acc->type);
  if (components == 0) {
    why = accessorPointer(index) + ": type " + typeName(acc->type) +
          " is not a vertex attribute or index type";
    return false;
  }
  element = size_t(bytes) * size_t(components);
  if (acc->count == 0) {
    why = accessorPointer(index) + ": count 0 (glTF requires at least 1)";
    return false;
  }
  // Without a bufferView an accessor is zeros (plus its sparse values): nothing in the file
  // stands behind its count, so it may claim no more than a file at the size limit could hold.
  const int64_t limit = inputLimits().gltfFileBytes;
  if (acc->bufferView < 0 && acc->count > size_t(limit) / element) {
    why = accessorPointer(index) + ": count " + std::to_string(acc->count) +
          " without a bufferView claims more bytes than a glTF file may hold, " +
          overLimit(&InputLimits::gltfFileBytes);
    return false;
  }
  return true;
}

// Applies an accessor's sparse substitution through `apply(element, valueBytes)`.
template <typename Apply>
bool applySparse(const tinygltf::Model& model, int index, size_t element, Apply apply,
                 std::string& why) {
  const tinygltf::Accessor& acc = model.accessors[size_t(index)];
  if (!acc.sparse.isSparse) return true;
  const std::string where = accessorPointer(index) + "/sparse";
  if (acc.sparse.count < 1 || size_t(acc.sparse.count) > acc.count) {
    why = where + ": count " + std::to_string(acc.sparse.count) +
          " is outside 1 to the accessor's count " + std::to_string(acc.count);
    return false;
  }
  const int indexType = acc.sparse.indices.componentType;
  if (!isIndexType(indexType)) {
    why = where + "/indices: componentType " + std::to_string(indexType) +
          " is not an unsigned byte, short or int";
    return false;
  }
  if (acc.sparse.indices.byteOffset < 0 || acc.sparse.values.byteOffset < 0) {
    why = where + ": a negative byteOffset";
    return false;
  }
  const size_t n = size_t(acc.sparse.count);
  Elements indices, values;
  if (!locate(model, where + "/indices", acc.sparse.indices.bufferView,
              size_t(acc.sparse.indices.byteOffset), n, size_t(componentBytes(indexType)), false,
              indices, why) ||
      !locate(model, where + "/values", acc.sparse.values.bufferView,
              size_t(acc.sparse.values.byteOffset), n, element, false, values, why))
    return false;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t target = decodeIndex(indices.data + i * indices.stride, indexType);
    if (target >= acc.count) {
      why = where + "/indices: index " + std::to_string(target) + " (entry " +
            std::to_string(i) + ") is past the accessor's count " + std::to_string(acc.count);
      return false;
    }
    apply(size_t(target), values.data + i * values.stride);
  }
  return true;
}

}  // namespace

std::string accessorPointer(int index) { return "/accessors/" + std::to_string(index); }

bool bufferViewBytes(const tinygltf::Model& model, int index, const uint8_t*& data,
                     size_t& size, std::string& why) {
  if (index < 0 || size_t(index) >= model.bufferViews.size()) {
    why = "does not exist (the file has " + std::to_string(model.bufferViews.size()) + ")";
    return false;
  }
  const tinygltf::BufferView& view = model.bufferViews[size_t(index)];
  const std::string where = "/bufferViews/" + std::to_string(index);
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
    why = where + ": buffer " + std::to_string(view.buffer) + " does not exist";
    return false;
  }
  const std::vector<unsigned char>& bytes = model.buffers[size_t(view.buffer)].data;
  size_t end = 0;
  if (__builtin_add_overflow(view.byteOffset, view.byteLength, &end) || end > bytes.size()) {
    why = where + ": byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
          std::to_string(view.byteLength) + " exceeds its buffer (byteLength " +
          std::to_string(bytes.size()) + ")";
    return false;
  }
  data = bytes.data() + view.byteOffset;
  size = view.byteLength;
  return true;
}

bool readFloatAccessor(const tinygltf::Model& model, int index, const std::vector<int>& allowed,
                       std::vector<float>& out, size_t& count, int& components,
                       std::string& why) {
  const tinygltf::Accessor* acc = nullptr;
  size_t element = 0;
  if (!checkAccessor(model, index, acc, element, why)) return false;
  components = typeComponents(acc->type);
  if (std::find(allowed.begin(), allowed.end(), components) == allowed.end()) {
    why = accessorPointer(index) + ": type " + typeName(acc->type) + " where " +
          typeName(allowed.front()) + " is expected";
    return false;
  }
  Elements elements;
  if (acc->bufferView >= 0 && !locate(model, accessorPointer(index), acc->bufferView,
                                      acc->byteOffset, acc->count, element, true, elements, why))
    return false;
  const size_t bytes = size_t(componentBytes(acc->componentType));
  const auto decodeElement = [&](const uint8_t* src, float* dst) {
    for (int c = 0; c < components; ++c)
      dst[c] = decode(src + size_t(c) * bytes, acc->componentType, acc->normalized);
  };
  count = acc->count;
  out.assign(count * size_t(components), 0.0f);
  if (elements.data)
    for (size_t i = 0; i < count; ++i)
      decodeElement(elements.data + i * elements.stride, out.data() + i * size_t(components));
  return applySparse(
      model, index, element,
      [&](size_t i, const uint8_t* src) { decodeElement(src, out.data() + i * size_t(components)); },
      why);
}

bool readIndexAccessor(const tinygltf::Model& model, int index, std::vector<uint32_t>& out,
                       std::string& why) {
  const tinygltf::Accessor* acc = nullptr;
  size_t element = 0;
  if (!checkAccessor(model, index, acc, element, why)) return false;
  if (acc->type != TINYGLTF_TYPE_SCALAR || !isIndexType(acc->componentType)) {
    why = accessorPointer(index) + ": indices must be SCALAR unsigned byte, short or int (type " +
          typeName(acc->type) + ", componentType " + std::to_string(acc->componentType) + ")";
    return false;
  }
  Elements elements;
  if (acc->bufferView >= 0 && !locate(model, accessorPointer(index), acc->bufferView,
                                      acc->byteOffset, acc->count, element, true, elements, why))
    return false;
  out.assign(acc->count, 0u);
  if (elements.data)
    for (size_t i = 0; i < acc->count; ++i)
      out[i] = decodeIndex(elements.data + i * elements.stride, acc->componentType);
  return applySparse(
      model, index, element,
      [&](size_t i, const uint8_t* src) { out[i] = decodeIndex(src, acc->componentType); }, why);
}

}  // namespace td::gltf
