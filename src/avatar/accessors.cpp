// Accessor reads where a wrong number in the JSON becomes a message, not a read past a buffer.
#include "accessors.hpp"

#include <algorithm>
#include <cstring>

namespace mesen::avatar::detail {
namespace {

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // INT and DOUBLE are not glTF 2.0 accessor types
  }
}

// Rows and columns; a matrix's columns start on 4-byte boundaries (glTF 2.0 §3.6.2.4).
struct Shape {
  int rows = 0;
  int columns = 0;
};
Shape shape_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return {1, 1};
    case TINYGLTF_TYPE_VEC2: return {2, 1};
    case TINYGLTF_TYPE_VEC3: return {3, 1};
    case TINYGLTF_TYPE_VEC4: return {4, 1};
    case TINYGLTF_TYPE_MAT2: return {2, 2};
    case TINYGLTF_TYPE_MAT3: return {3, 3};
    case TINYGLTF_TYPE_MAT4: return {4, 4};
    default: return {};
  }
}

double read_component(const std::uint8_t* p, int type, bool normalized) {
  // glTF 2.0 §3.11: normalised signed values are max(c / (2^(n-1) - 1), -1).
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

bool add_overflows(std::size_t a, std::size_t b, std::size_t* sum) { return __builtin_add_overflow(a, b, sum); }

// The checked byte range of a buffer view: {data, length}.
struct ViewBytes {
  const std::uint8_t* data = nullptr;
  std::size_t length = 0;
  std::size_t stride = 0;
};
ViewBytes view_bytes(LoadContext& ctx, const tinygltf::Model& model, int view_index, const std::string& what) {
  if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size())
    ctx.fail(what + ": bufferView " + std::to_string(view_index) + " does not exist (there are " +
             std::to_string(model.bufferViews.size()) + ")");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
  const std::string name = "bufferView " + std::to_string(view_index);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    ctx.fail(what + ": " + name + " names buffer " + std::to_string(view.buffer) + ", which does not exist");
  const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  std::size_t end = 0;
  if (add_overflows(view.byteOffset, view.byteLength, &end) || end > data.size())
    ctx.fail(what + ": " + name + " (bytes " + std::to_string(view.byteOffset) + "+" + std::to_string(view.byteLength) +
             ") reads past the end of buffer " + std::to_string(view.buffer) + " (" + std::to_string(data.size()) +
             " bytes; truncated file or missing .bin?)");
  if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252))
    ctx.fail(what + ": " + name + " has byteStride " + std::to_string(view.byteStride) + " (glTF allows 4…252)");
  return {data.data() + view.byteOffset, view.byteLength, view.byteStride};
}

}  // namespace

std::vector<std::uint8_t> buffer_view_bytes(LoadContext& ctx, const tinygltf::Model& model, int view, const std::string& what) {
  const ViewBytes bytes = view_bytes(ctx, model, view, what);
  ctx.reserve(bytes.length, what);
  return {bytes.data, bytes.data + bytes.length};
}

DecodedAccessor decode_accessor(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    ctx.fail(what + ": accessor " + std::to_string(index) + " does not exist (there are " +
             std::to_string(model.accessors.size()) + ")");
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
  const std::string name = what + ": accessor " + std::to_string(index);
  const int csize = component_size(acc.componentType);
  if (csize == 0) ctx.fail(name + " has componentType " + std::to_string(acc.componentType) + " (not a glTF 2.0 type)");
  const Shape shape = shape_of(acc.type);
  if (shape.rows == 0) ctx.fail(name + " has an unknown type");

  DecodedAccessor out;
  out.components = shape.rows * shape.columns;
  out.count = acc.count;
  out.component_type = acc.componentType;
  const std::size_t per_element_bytes = sizeof(double) * static_cast<std::size_t>(out.components);
  if (acc.count > ctx.options.max_decoded_bytes / per_element_bytes)
    ctx.fail(name + " has count " + std::to_string(acc.count) + " (absurd)");
  ctx.reserve(acc.count * per_element_bytes, name);
  out.values.assign(acc.count * static_cast<std::size_t>(out.components), 0.0);  // no bufferView: zeros (§3.6.2.3)

  const std::size_t column_bytes = (static_cast<std::size_t>(shape.rows * csize) + (shape.columns > 1 ? 3u : 0u)) &
                                   ~std::size_t{shape.columns > 1 ? 3u : 0u};
  const std::size_t element_bytes = column_bytes * static_cast<std::size_t>(shape.columns);
  auto read_element = [&](const std::uint8_t* p, std::size_t element) {
    for (int c = 0; c < shape.columns; ++c)
      for (int r = 0; r < shape.rows; ++r)
        out.values[element * out.components + static_cast<std::size_t>(c * shape.rows + r)] =
            read_component(p + column_bytes * static_cast<std::size_t>(c) + static_cast<std::size_t>(r * csize),
                           acc.componentType, acc.normalized);
  };

  if (acc.bufferView >= 0 && acc.count > 0) {
    const ViewBytes view = view_bytes(ctx, model, acc.bufferView, name);
    const std::size_t stride = view.stride != 0 ? view.stride : element_bytes;
    if (stride < element_bytes)
      ctx.fail(name + ": byteStride " + std::to_string(stride) + " is shorter than one element (" +
               std::to_string(element_bytes) + " bytes)");
    std::size_t end = 0;
    if (add_overflows(acc.byteOffset, stride * (acc.count - 1) + element_bytes, &end) || end > view.length)
      ctx.fail(name + " (" + std::to_string(acc.count) + " elements from byte " + std::to_string(acc.byteOffset) +
               ") reads past the end of bufferView " + std::to_string(acc.bufferView) + " (" +
               std::to_string(view.length) + " bytes; truncated file?)");
    for (std::size_t i = 0; i < acc.count; ++i) read_element(view.data + acc.byteOffset + stride * i, i);
  }

  if (acc.sparse.isSparse) {  // §3.6.2.3: replace some elements
    const auto& sparse = acc.sparse;
    if (sparse.count < 1 || static_cast<std::size_t>(sparse.count) > acc.count)
      ctx.fail(name + ": sparse count " + std::to_string(sparse.count) + " is not within 1…" + std::to_string(acc.count));
    const auto n = static_cast<std::size_t>(sparse.count);
    const int isize = component_size(sparse.indices.componentType);
    if (isize == 0 || sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
      ctx.fail(name + ": sparse indices must be unsigned integers");
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) ctx.fail(name + ": negative sparse byteOffset");
    const ViewBytes iview = view_bytes(ctx, model, sparse.indices.bufferView, name + " sparse indices");
    const ViewBytes vview = view_bytes(ctx, model, sparse.values.bufferView, name + " sparse values");
    const auto ioffset = static_cast<std::size_t>(sparse.indices.byteOffset);
    const auto voffset = static_cast<std::size_t>(sparse.values.byteOffset);
    if (ioffset + n * static_cast<std::size_t>(isize) > iview.length)
      ctx.fail(name + ": sparse indices read past the end of bufferView " + std::to_string(sparse.indices.bufferView));
    if (voffset + n * element_bytes > vview.length)
      ctx.fail(name + ": sparse values read past the end of bufferView " + std::to_string(sparse.values.bufferView));
    for (std::size_t k = 0; k < n; ++k) {
      const auto target = static_cast<std::size_t>(
          read_component(iview.data + ioffset + k * static_cast<std::size_t>(isize), sparse.indices.componentType, false));
      if (target >= acc.count)
        ctx.fail(name + ": sparse index " + std::to_string(target) + " is past its " + std::to_string(acc.count) +
                 " elements");
      read_element(vview.data + voffset + k * element_bytes, target);
    }
  }
  return out;
}

namespace {
void require_type(LoadContext& ctx, const DecodedAccessor& a, int components, int index, const std::string& what,
                  const char* type_name) {
  if (a.components != components)
    ctx.fail(what + ": accessor " + std::to_string(index) + " has " + std::to_string(a.components) +
             " components per element, expected " + type_name);
}
}  // namespace

std::vector<glm::vec2> read_vec2s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what) {
  const DecodedAccessor a = decode_accessor(ctx, model, index, what);
  require_type(ctx, a, 2, index, what, "VEC2");
  std::vector<glm::vec2> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i) out[i] = {a.at(i, 0), a.at(i, 1)};
  return out;
}

std::vector<glm::vec3> read_vec3s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what) {
  const DecodedAccessor a = decode_accessor(ctx, model, index, what);
  require_type(ctx, a, 3, index, what, "VEC3");
  std::vector<glm::vec3> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i) out[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2)};
  return out;
}

std::vector<glm::vec4> read_vec4s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what,
                                  float w_if_vec3) {
  const DecodedAccessor a = decode_accessor(ctx, model, index, what);
  if (a.components != 3) require_type(ctx, a, 4, index, what, "VEC4");
  std::vector<glm::vec4> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i)
    out[i] = {a.at(i, 0), a.at(i, 1), a.at(i, 2), a.components == 4 ? a.at(i, 3) : w_if_vec3};
  return out;
}

std::vector<glm::mat4> read_mat4s(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what) {
  const DecodedAccessor a = decode_accessor(ctx, model, index, what);
  require_type(ctx, a, 16, index, what, "MAT4");
  std::vector<glm::mat4> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) out[i][c][r] = static_cast<float>(a.at(i, c * 4 + r));  // column-major, as GLM
  return out;
}

std::vector<std::uint32_t> read_indices(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what) {
  const DecodedAccessor a = decode_accessor(ctx, model, index, what);
  require_type(ctx, a, 1, index, what, "SCALAR");
  if (a.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    ctx.fail(what + ": accessor " + std::to_string(index) + " holds indices that are not unsigned integers");
  std::vector<std::uint32_t> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i) out[i] = static_cast<std::uint32_t>(a.values[i]);
  return out;
}

std::vector<glm::u16vec4> read_joints(LoadContext& ctx, const tinygltf::Model& model, int index, const std::string& what) {
  const DecodedAccessor a = decode_accessor(ctx, model, index, what);
  require_type(ctx, a, 4, index, what, "VEC4");
  if (a.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
    ctx.fail(what + ": accessor " + std::to_string(index) + " holds joints that are not UNSIGNED_BYTE or UNSIGNED_SHORT");
  std::vector<glm::u16vec4> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < 4; ++c) out[i][c] = static_cast<std::uint16_t>(a.at(i, c));
  return out;
}

}  // namespace mesen::avatar::detail
