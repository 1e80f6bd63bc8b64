// save_gltf: builds a tinygltf::Model from a flattened Scene (one node per mesh, identity
// transforms, PNG textures in the binary buffer) and lets tinygltf serialise it.

#include "komorebi/base/error.hpp"
#include "komorebi/scene/gltf.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <optional>
#include <stb/stb_image_write.h>
#include <tiny_gltf.h>

namespace kmr::scene {
namespace {

/// Accumulates one binary buffer and the views and accessors into it.
struct ModelBuilder {
    tinygltf::Model model;

    /// Appends `bytes` (4-byte aligned) as a new bufferView; returns its index.
    int add_view(const void* data, size_t bytes, int target) {
        std::vector<unsigned char>& buf = model.buffers[0].data;
        buf.resize((buf.size() + 3) / 4 * 4, 0);
        tinygltf::BufferView view;
        view.buffer = 0;
        view.byteOffset = buf.size();
        view.byteLength = bytes;
        view.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buf.insert(buf.end(), p, p + bytes);
        model.bufferViews.push_back(view);
        return static_cast<int>(model.bufferViews.size() - 1);
    }

    /// Adds a tightly packed float accessor of `components` per element.
    template <typename Vec> int add_floats(const std::vector<Vec>& data, int type, bool with_bounds = false) {
        constexpr int n = sizeof(Vec) / sizeof(float);
        tinygltf::Accessor acc;
        acc.bufferView = add_view(data.data(), data.size() * sizeof(Vec), TINYGLTF_TARGET_ARRAY_BUFFER);
        acc.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        acc.count = data.size();
        acc.type = type;
        if (with_bounds) { // required by the spec for POSITION
            acc.minValues.assign(n, 1e30);
            acc.maxValues.assign(n, -1e30);
            for (const Vec& v : data)
                for (int c = 0; c < n; ++c) {
                    acc.minValues[c] = std::min<double>(acc.minValues[c], v[c]);
                    acc.maxValues[c] = std::max<double>(acc.maxValues[c], v[c]);
                }
        }
        model.accessors.push_back(acc);
        return static_cast<int>(model.accessors.size() - 1);
    }

    int add_indices(const std::vector<uint32_t>& idx) {
        tinygltf::Accessor acc;
        acc.bufferView = add_view(idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        acc.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        acc.count = idx.size();
        acc.type = TINYGLTF_TYPE_SCALAR;
        model.accessors.push_back(acc);
        return static_cast<int>(model.accessors.size() - 1);
    }
};

/// Each instance as translation, rotation (x, y, z, w) and scale, when every one of them is
/// exactly that (no shear: the TRS matrix rebuilds it to 1e-5); nothing otherwise.
struct Trs {
    std::vector<glm::vec3> translation, scale;
    std::vector<glm::vec4> rotation;
};
std::optional<Trs> as_trs(const std::vector<Instance>& instances) {
    Trs out;
    for (const Instance& at : instances) {
        const glm::mat4 m = at.matrix();
        glm::vec3 scale(glm::length(glm::vec3(m[0])), glm::length(glm::vec3(m[1])), glm::length(glm::vec3(m[2])));
        if (glm::determinant(glm::mat3(m)) < 0.0f) scale.x = -scale.x;
        if (!(scale.x != 0.0f && scale.y != 0.0f && scale.z != 0.0f)) return std::nullopt;
        const glm::mat3 rotation(glm::vec3(m[0]) / scale.x, glm::vec3(m[1]) / scale.y, glm::vec3(m[2]) / scale.z);
        const glm::quat q = glm::normalize(glm::quat_cast(rotation));
        const glm::mat4 rebuilt =
            glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(m[3])) * glm::mat4_cast(q), scale);
        for (int c = 0; c < 4; ++c)
            if (glm::any(glm::greaterThan(glm::abs(rebuilt[c] - m[c]), glm::vec4(1e-5f * (1.0f + glm::length(m[c]))))))
                return std::nullopt;
        out.translation.push_back(glm::vec3(m[3]));
        out.rotation.emplace_back(q.x, q.y, q.z, q.w);
        out.scale.push_back(scale);
    }
    return out;
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    const auto* p = static_cast<const unsigned char*>(data);
    out->insert(out->end(), p, p + size);
}

void validate(const Scene& scene, const std::string& path) {
    auto fail = [&](const std::string& what) { throw InputError(path + ": cannot save: " + what); };
    for (size_t t = 0; t < scene.textures.size(); ++t) {
        const Texture& tex = scene.textures[t];
        if (tex.width == 0 || tex.height == 0 || tex.rgba.size() != size_t(tex.width) * tex.height * 4)
            fail("texture " + std::to_string(t) + " has " + std::to_string(tex.rgba.size()) + " bytes for " +
                 std::to_string(tex.width) + "x" + std::to_string(tex.height));
    }
    for (size_t m = 0; m < scene.materials.size(); ++m) {
        const int t = scene.materials[m].base_color_texture;
        if (t >= 0 && static_cast<size_t>(t) >= scene.textures.size())
            fail("material " + std::to_string(m) + ": texture " + std::to_string(t) + " out of range");
    }
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& mesh = scene.meshes[i];
        const std::string where = "mesh " + std::to_string(i) + " ('" + mesh.name + "')";
        const size_t n = mesh.positions.size();
        if (mesh.material >= scene.materials.size()) fail(where + ": material out of range");
        if ((!mesh.normals.empty() && mesh.normals.size() != n) || (!mesh.uvs.empty() && mesh.uvs.size() != n) ||
            (!mesh.wind.empty() && mesh.wind.size() != n))
            fail(where + ": attribute count differs from position count");
        if (mesh.indices.size() % 3 != 0) fail(where + ": index count is not a multiple of 3");
        for (uint32_t idx : mesh.indices)
            if (idx >= n) fail(where + ": index " + std::to_string(idx) + " out of range");
    }
}

} // namespace

void save_gltf(const Scene& scene, const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".gltf" && ext != ".glb") throw InputError(path + ": cannot save: extension must be .gltf or .glb");
    const bool binary = ext == ".glb";
    validate(scene, path);

    ModelBuilder b;
    tinygltf::Model& m = b.model;
    m.asset.version = "2.0";
    m.asset.generator = "Komorebi kmr::scene::save_gltf";
    m.buffers.emplace_back();

    for (size_t t = 0; t < scene.textures.size(); ++t) {
        const Texture& tex = scene.textures[t];
        std::vector<unsigned char> png;
        if (!stbi_write_png_to_func(append_bytes, &png, static_cast<int>(tex.width), static_cast<int>(tex.height), 4,
                                    tex.rgba.data(), static_cast<int>(tex.width * 4)))
            throw InputError(path + ": cannot save: texture " + std::to_string(t) + " failed to encode as PNG");
        tinygltf::Image img;
        img.name = tex.name;
        img.mimeType = "image/png";
        img.bufferView = b.add_view(png.data(), png.size(), 0);
        m.images.push_back(img);
        tinygltf::Texture gt;
        gt.source = static_cast<int>(t);
        m.textures.push_back(gt);
    }

    for (const Material& src : scene.materials) {
        tinygltf::Material mat;
        mat.name = src.name;
        mat.alphaMode = src.alpha_mode == AlphaMode::Mask    ? "MASK"
                        : src.alpha_mode == AlphaMode::Blend ? "BLEND"
                                                             : "OPAQUE";
        mat.alphaCutoff = src.alpha_cutoff;
        mat.doubleSided = src.double_sided;
        const glm::vec4& f = src.base_color_factor;
        mat.pbrMetallicRoughness.baseColorFactor = {f.r, f.g, f.b, f.a};
        mat.pbrMetallicRoughness.baseColorTexture.index = src.base_color_texture;
        m.materials.push_back(mat);
    }

    tinygltf::Scene gscene;
    bool uses_gpu_instancing = false;
    for (const Mesh& src : scene.meshes) {
        tinygltf::Primitive prim;
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.material = static_cast<int>(src.material);
        prim.attributes["POSITION"] = b.add_floats(src.positions, TINYGLTF_TYPE_VEC3, true);
        if (!src.normals.empty()) prim.attributes["NORMAL"] = b.add_floats(src.normals, TINYGLTF_TYPE_VEC3);
        if (!src.uvs.empty()) prim.attributes["TEXCOORD_0"] = b.add_floats(src.uvs, TINYGLTF_TYPE_VEC2);
        if (!src.wind.empty()) {
            std::vector<glm::vec3> pivot, params;
            for (const WindVertex& w : src.wind) {
                pivot.push_back(w.pivot);
                params.emplace_back(w.branch_weight, w.flutter_weight, w.phase);
            }
            prim.attributes["_WIND_PIVOT"] = b.add_floats(pivot, TINYGLTF_TYPE_VEC3);
            prim.attributes["_WIND_PARAMS"] = b.add_floats(params, TINYGLTF_TYPE_VEC3);
        }
        prim.indices = b.add_indices(src.indices);
        tinygltf::Mesh mesh;
        mesh.name = src.name;
        mesh.primitives.push_back(prim);
        mesh.extras = tinygltf::Value(tinygltf::Value::Object{{"komorebi_casts", tinygltf::Value(src.casts)},
                                                              {"komorebi_receives", tinygltf::Value(src.receives)}});
        m.meshes.push_back(mesh);
        // An instanced mesh of translations, rotations and scales: one node with
        // EXT_mesh_gpu_instancing (40 bytes a copy); one with any other placement: a node per
        // instance with its matrix (node instancing, exact for any affine placement).
        if (const std::optional<Trs> trs = src.instances.empty() ? std::nullopt : as_trs(src.instances)) {
            tinygltf::Node node;
            node.name = src.name;
            node.mesh = static_cast<int>(m.meshes.size() - 1);
            tinygltf::Value::Object attributes{
                {"TRANSLATION", tinygltf::Value(b.add_floats(trs->translation, TINYGLTF_TYPE_VEC3))},
                {"ROTATION", tinygltf::Value(b.add_floats(trs->rotation, TINYGLTF_TYPE_VEC4))},
                {"SCALE", tinygltf::Value(b.add_floats(trs->scale, TINYGLTF_TYPE_VEC3))}};
            node.extensions["EXT_mesh_gpu_instancing"] =
                tinygltf::Value(tinygltf::Value::Object{{"attributes", tinygltf::Value(attributes)}});
            gscene.nodes.push_back(static_cast<int>(m.nodes.size()));
            m.nodes.push_back(node);
            uses_gpu_instancing = true;
            continue;
        }
        for (size_t k = 0; k < src.copies(); ++k) {
            tinygltf::Node node;
            node.name = src.instances.empty() ? src.name : src.name + "#" + std::to_string(k);
            node.mesh = static_cast<int>(m.meshes.size() - 1);
            if (!src.instances.empty()) {
                const glm::mat4 at = src.instances[k].matrix();
                node.matrix.assign(glm::value_ptr(at), glm::value_ptr(at) + 16);
            }
            gscene.nodes.push_back(static_cast<int>(m.nodes.size()));
            m.nodes.push_back(node);
        }
    }
    m.scenes.push_back(gscene);
    m.defaultScene = 0;
    if (uses_gpu_instancing) m.extensionsUsed.push_back("EXT_mesh_gpu_instancing");

    tinygltf::TinyGLTF gltf;
    if (!gltf.WriteGltfSceneToFile(&m, path, /*embedImages=*/true, /*embedBuffers=*/true,
                                   /*prettyPrint=*/!binary, binary))
        throw InputError(path + ": cannot write file");
}

} // namespace kmr::scene
