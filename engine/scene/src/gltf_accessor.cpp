#include "gltf_accessor.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace kmr::scene::detail {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& where, int index, const std::string& what) {
    throw InputError(file + ": " + where + ": accessor " + std::to_string(index) + " " + what);
}

/// Reads one component of `type` at `p` as a double, normalising if asked.
double read_component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p, 4);
        return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = static_cast<int8_t>(*p);
        return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : double(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return normalized ? v / 4294967295.0 : v;
    }
    default:
        return 0.0;
    }
}

/// A validated view of `count` elements of `elem_size` bytes, `stride` apart.
struct ByteView {
    const unsigned char* data = nullptr;
    size_t stride = 0;
};

/// Resolves bufferView `view` + `offset` for `count` elements of `elem_size` bytes.
ByteView resolve(const tinygltf::Model& model, int view, size_t offset, size_t count, size_t elem_size,
                 size_t stride_override, const std::string& file, const std::string& where, int index) {
    if (view < 0 || static_cast<size_t>(view) >= model.bufferViews.size())
        fail(file, where, index,
             "refers to bufferView " + std::to_string(view) + " out of range (" +
                 std::to_string(model.bufferViews.size()) + " views)");
    const tinygltf::BufferView& bv = model.bufferViews[view];
    if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
        fail(file, where, index,
             "bufferView " + std::to_string(view) + " refers to buffer " + std::to_string(bv.buffer) + " out of range");
    const std::vector<unsigned char>& buf = model.buffers[bv.buffer].data;
    if (bv.byteOffset + bv.byteLength > buf.size())
        fail(file, where, index,
             "bufferView " + std::to_string(view) + " extends past the end of buffer " + std::to_string(bv.buffer));
    const size_t stride = stride_override ? stride_override : (bv.byteStride ? bv.byteStride : elem_size);
    if (count > 0 && offset + stride * (count - 1) + elem_size > bv.byteLength)
        fail(file, where, index,
             "out of range: " + std::to_string(count) + " elements do not fit bufferView " + std::to_string(view));
    return {buf.data() + bv.byteOffset + offset, stride};
}

const tinygltf::Accessor& get_accessor(const tinygltf::Model& model, int index, const std::string& file,
                                       const std::string& where) {
    if (index < 0 || static_cast<size_t>(index) >= model.accessors.size())
        fail(file, where, index, "out of range (" + std::to_string(model.accessors.size()) + " accessors)");
    return model.accessors[index];
}

} // namespace

std::vector<float> read_float_accessor(const tinygltf::Model& model, int index, int components, const std::string& file,
                                       const std::string& where) {
    const tinygltf::Accessor& acc = get_accessor(model, index, file, where);
    const int n = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(acc.type));
    const int csize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(acc.componentType));
    if (n != components || csize <= 0)
        fail(file, where, index,
             "has " + std::to_string(n) + " components of type " + std::to_string(acc.componentType) + ", expected " +
                 std::to_string(components));
    const size_t elem = static_cast<size_t>(n * csize);
    std::vector<float> out(acc.count * static_cast<size_t>(n), 0.0f);
    auto read_elements = [&](const ByteView& v, size_t count, auto&& target) {
        for (size_t i = 0; i < count; ++i)
            for (int c = 0; c < n; ++c)
                target(i)[c] = static_cast<float>(
                    read_component(v.data + i * v.stride + c * csize, acc.componentType, acc.normalized));
    };
    if (acc.bufferView >= 0) {
        const ByteView v = resolve(model, acc.bufferView, acc.byteOffset, acc.count, elem, 0, file, where, index);
        read_elements(v, acc.count, [&](size_t i) { return &out[i * n]; });
    }
    if (acc.sparse.isSparse) {
        const size_t count = static_cast<size_t>(std::max(acc.sparse.count, 0));
        const int itype = acc.sparse.indices.componentType;
        const int isize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(itype));
        if (isize <= 0 || itype == TINYGLTF_COMPONENT_TYPE_FLOAT)
            fail(file, where, index, "has sparse indices of invalid type");
        const ByteView iv =
            resolve(model, acc.sparse.indices.bufferView, static_cast<size_t>(acc.sparse.indices.byteOffset), count,
                    static_cast<size_t>(isize), static_cast<size_t>(isize), file, where, index);
        const ByteView vv =
            resolve(model, acc.sparse.values.bufferView, static_cast<size_t>(acc.sparse.values.byteOffset), count, elem,
                    elem, file, where, index);
        for (size_t s = 0; s < count; ++s) {
            const auto target = static_cast<size_t>(read_component(iv.data + s * iv.stride, itype, false));
            if (target >= acc.count)
                fail(file, where, index, "has sparse index " + std::to_string(target) + " out of range");
            read_elements(ByteView{vv.data + s * vv.stride, vv.stride}, 1, [&](size_t) { return &out[target * n]; });
        }
    }
    // glTF's floats are finite: a NaN position or placement would reach every pass and the
    // culling's bounds unseen.
    for (size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            fail(file, where, index,
                 "element " + std::to_string(i / size_t(n)) + " component " + std::to_string(i % size_t(n)) +
                     " is not a finite number (" + std::to_string(out[i]) + ")");
    return out;
}

std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int index, const std::string& file,
                                          const std::string& where) {
    const tinygltf::Accessor& acc = get_accessor(model, index, file, where);
    const int t = acc.componentType;
    if (acc.type != TINYGLTF_TYPE_SCALAR ||
        (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
         t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
        fail(file, where, index, "is not a scalar unsigned-integer index accessor");
    // Indices are integers; read them through the float path only when sparse (rare),
    // otherwise directly so that 32-bit values stay exact.
    if (acc.sparse.isSparse) {
        std::vector<float> f = read_float_accessor(model, index, 1, file, where);
        return std::vector<uint32_t>(f.begin(), f.end());
    }
    std::vector<uint32_t> out(acc.count);
    if (acc.bufferView < 0) return out;
    const size_t size = static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(t)));
    const ByteView v = resolve(model, acc.bufferView, acc.byteOffset, acc.count, size, 0, file, where, index);
    for (size_t i = 0; i < acc.count; ++i)
        out[i] = static_cast<uint32_t>(read_component(v.data + i * v.stride, t, false));
    return out;
}

} // namespace kmr::scene::detail
