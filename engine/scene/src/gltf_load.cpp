// load_gltf: tinygltf parses the file; this file validates what Komorebi uses and
// resolves the node hierarchy: a mesh that one node places becomes a world-space triangle
// mesh, a mesh placed by several nodes or by EXT_mesh_gpu_instancing is kept once with an
// instance per placement.

#include "gltf_accessor.hpp"
#include "gltf_guards.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/scene/derived_wind.hpp"
#include "komorebi/scene/gltf.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <new>
#include <sstream>

namespace kmr::scene {
namespace {

using detail::image_view_error;
using detail::load_glb;
using detail::read_float_accessor;
using detail::read_index_accessor;
using detail::read_whole_file;

/// Image decode failures, recorded by decode_image instead of failing the whole parse,
/// so that load_gltf can name the material and apply GltfLoadOptions.
struct DecodeFailures {
    std::map<int, std::string> by_image;
    const tinygltf::Model* model = nullptr; // being parsed: its buffers and views are read
};

bool decode_image(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int req_width,
                  int req_height, const unsigned char* bytes, int size, void* user_data) {
    auto* failures = static_cast<DecodeFailures*>(user_data);
    if (const std::string e = image_view_error(*failures->model, *image); !e.empty()) {
        *err += "image " + std::to_string(index) + ": " + e;
        return false;
    }
    std::string decode_err;
    if (!tinygltf::LoadImageData(image, index, &decode_err, warn, req_width, req_height, bytes, size, nullptr)) {
        failures->by_image[index] = decode_err.empty() ? "cannot decode" : decode_err;
        image->image.clear();
    }
    return true;
}

/// How a material samples its base colour texture: which UV set, and the
/// KHR_texture_transform matrix applied to it.
struct UvMapping {
    int texcoord = 0;
    glm::mat3 transform{1.0f};
};

/// State shared while converting one file.
struct Loader {
    std::string file;
    const tinygltf::Model& model;
    std::vector<std::string>* warnings;
    GltfLoadOptions options;
    DecodeFailures failures;
    Scene scene;
    std::vector<UvMapping> uv_mappings; ///< per scene material
    std::map<int, int> texture_of_image;
    int default_material = -1;
    size_t skipped_primitives = 0;

    [[noreturn]] void fail(const std::string& what) const { throw InputError(file + ": " + what); }

    /// The host ran out of memory copying a node's mesh into world space: says which, and
    /// how much the copies already made hold (kmr::RuntimeError, never a bare bad_alloc).
    [[noreturn]] void out_of_memory(int node_index, int mesh_index, size_t prim_index) {
        size_t held = 0;
        for (const Mesh& m : scene.meshes)
            held += m.positions.size() * sizeof(glm::vec3) + m.normals.size() * sizeof(glm::vec3) +
                    m.uvs.size() * sizeof(glm::vec2) + m.wind.size() * sizeof(WindVertex) +
                    m.indices.size() * sizeof(uint32_t);
        const tinygltf::Mesh& src = model.meshes[mesh_index];
        const auto position = src.primitives[prim_index].attributes.find("POSITION");
        const size_t vertices = position == src.primitives[prim_index].attributes.end() || position->second < 0 ||
                                        size_t(position->second) >= model.accessors.size()
                                    ? 0
                                    : model.accessors[position->second].count;
        // The load has failed: free the copies first, so that the message itself can be
        // allocated (at the address-space limit even a few bytes may not be).
        const size_t copies = scene.meshes.size();
        std::vector<Mesh>().swap(scene.meshes);
        char text[400];
        std::snprintf(text, sizeof text,
                      ": out of host memory copying mesh '%s' (%zu vertices) into world space for node %d; the %zu "
                      "mesh copies made so far hold %.1f MiB (a mesh placed by one node is copied; nodes sharing one "
                      "mesh, or EXT_mesh_gpu_instancing, keep one)",
                      src.name.empty() ? ("mesh " + std::to_string(mesh_index)).c_str() : src.name.c_str(), vertices,
                      node_index, copies, double(held) / (1024.0 * 1024.0));
        throw RuntimeError(file + text);
    }
    void warn(const std::string& what) const {
        if (warnings) warnings->push_back(file + ": " + what);
    }

    /// Returns the scene texture for image `image_index`, decoding it to RGBA8, or -1
    /// (with a warning) if it is missing and the options allow that.
    int convert_image(int image_index, const std::string& where) {
        if (auto it = texture_of_image.find(image_index); it != texture_of_image.end()) return it->second;
        if (image_index < 0 || static_cast<size_t>(image_index) >= model.images.size())
            fail(where + ": image " + std::to_string(image_index) + " out of range");
        const tinygltf::Image& img = model.images[image_index];
        const std::string label = "image " + std::to_string(image_index) +
                                  (img.uri.empty() || img.uri.rfind("data:", 0) == 0 ? "" : " ('" + img.uri + "')");
        if (img.image.empty() || img.width <= 0 || img.height <= 0) {
            auto f = failures.by_image.find(image_index);
            const std::string reason = f != failures.by_image.end() ? "cannot be decoded"
                                       : img.uri.empty()            ? "has no data"
                                                                    : "file not found";
            if (!options.allow_missing_textures) fail(where + ": " + label + " " + reason);
            warn(where + ": " + label + " " + reason + "; material treated as untextured");
            return texture_of_image[image_index] = -1;
        }
        Texture tex;
        tex.name = !img.name.empty()                                    ? img.name
                   : !img.uri.empty() && img.uri.rfind("data:", 0) != 0 ? img.uri
                                                                        : "image " + std::to_string(image_index);
        tex.width = static_cast<uint32_t>(img.width);
        tex.height = static_cast<uint32_t>(img.height);
        const size_t texels = size_t(tex.width) * tex.height;
        const size_t bytes = static_cast<size_t>(img.bits / 8);
        const size_t comp = static_cast<size_t>(img.component);
        if (comp < 1 || comp > 4 || (bytes != 1 && bytes != 2) || img.image.size() < texels * comp * bytes)
            fail(where + ": " + label + " has an unsupported pixel layout");
        tex.rgba.resize(texels * 4);
        for (size_t i = 0; i < texels; ++i) {
            uint8_t px[4] = {0, 0, 0, 255};
            for (size_t c = 0; c < comp; ++c)
                // 16-bit images: keep the high byte (little-endian storage).
                px[c] = img.image[(i * comp + c) * bytes + bytes - 1];
            if (comp == 1 || comp == 2) { // grey (+ alpha)
                px[3] = comp == 2 ? px[1] : 255;
                px[1] = px[2] = px[0];
            }
            std::copy(px, px + 4, tex.rgba.begin() + static_cast<std::ptrdiff_t>(i * 4));
        }
        scene.textures.push_back(std::move(tex));
        return texture_of_image[image_index] = static_cast<int>(scene.textures.size() - 1);
    }

    /// KHR_texture_transform on a texture reference, as the glTF matrix T * R * S.
    static UvMapping uv_mapping(const tinygltf::TextureInfo& info) {
        UvMapping m;
        m.texcoord = info.texCoord;
        auto ext = info.extensions.find("KHR_texture_transform");
        if (ext == info.extensions.end() || !ext->second.IsObject()) return m;
        const tinygltf::Value& v = ext->second;
        auto vec2 = [&](const char* key, glm::vec2 def) {
            const tinygltf::Value& a = v.Get(key);
            if (!a.IsArray() || a.ArrayLen() != 2) return def;
            return glm::vec2(a.Get(0).GetNumberAsDouble(), a.Get(1).GetNumberAsDouble());
        };
        const glm::vec2 offset = vec2("offset", glm::vec2(0.0f));
        const glm::vec2 scale = vec2("scale", glm::vec2(1.0f));
        const float r = v.Has("rotation") ? static_cast<float>(v.Get("rotation").GetNumberAsDouble()) : 0.0f;
        if (v.Has("texCoord")) m.texcoord = v.Get("texCoord").GetNumberAsInt();
        // Column-major glm: columns are (cos, -sin), (sin, cos) for the spec's rotation.
        const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
        const glm::mat3 rot(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
        const glm::mat3 s(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
        m.transform = t * rot * s;
        return m;
    }

    void convert_materials() {
        for (size_t i = 0; i < model.materials.size(); ++i) {
            const tinygltf::Material& src = model.materials[i];
            const std::string where = "material " + std::to_string(i);
            Material m;
            m.name = src.name;
            if (src.alphaMode == "MASK")
                m.alpha_mode = AlphaMode::Mask;
            else if (src.alphaMode == "BLEND")
                m.alpha_mode = AlphaMode::Blend;
            else if (src.alphaMode != "OPAQUE" && !src.alphaMode.empty())
                warn(where + ": unknown alphaMode '" + src.alphaMode + "', treated as OPAQUE");
            m.alpha_cutoff = static_cast<float>(src.alphaCutoff);
            const std::vector<double>& f = src.pbrMetallicRoughness.baseColorFactor;
            if (f.size() == 4) m.base_color_factor = glm::vec4(f[0], f[1], f[2], f[3]);
            m.double_sided = src.doubleSided;
            UvMapping uv;
            const tinygltf::TextureInfo& info = src.pbrMetallicRoughness.baseColorTexture;
            if (info.index >= 0) {
                const std::string tex_where = where + " baseColorTexture";
                if (static_cast<size_t>(info.index) >= model.textures.size())
                    fail(tex_where + ": texture " + std::to_string(info.index) + " out of range");
                const int source = model.textures[info.index].source;
                if (source < 0) fail(tex_where + ": texture " + std::to_string(info.index) + " has no image source");
                m.base_color_texture = convert_image(source, tex_where);
                uv = uv_mapping(info);
            }
            scene.materials.push_back(m);
            uv_mappings.push_back(uv);
        }
    }

    uint32_t material_for(int index, const std::string& where) {
        if (index >= 0) {
            if (static_cast<size_t>(index) >= model.materials.size())
                fail(where + ": material " + std::to_string(index) + " out of range");
            return static_cast<uint32_t>(index);
        }
        if (default_material < 0) {
            Material m;
            m.name = "default";
            scene.materials.push_back(m);
            uv_mappings.push_back({});
            default_material = static_cast<int>(scene.materials.size() - 1);
        }
        return static_cast<uint32_t>(default_material);
    }

    /// Triangle-list indices for a primitive of `mode` over `in` (already validated).
    static std::vector<uint32_t> to_triangle_list(int mode, const std::vector<uint32_t>& in) {
        if (mode == TINYGLTF_MODE_TRIANGLES)
            return {in.begin(), in.begin() + static_cast<std::ptrdiff_t>(in.size() / 3 * 3)};
        std::vector<uint32_t> out;
        for (size_t i = 0; i + 2 < in.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) // glTF spec: {i, i+1+i%2, i+2-i%2}
                out.insert(out.end(), {in[i], in[i + 1 + i % 2], in[i + 2 - i % 2]});
            else // fan: {i+1, i+2, 0}
                out.insert(out.end(), {in[i + 1], in[i + 2], in[0]});
        }
        return out;
    }

    void convert_primitive(const glm::mat4& world, int mesh_index, size_t prim_index) {
        const tinygltf::Mesh& src = model.meshes[mesh_index];
        const tinygltf::Primitive& prim = src.primitives[prim_index];
        const std::string where = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(prim_index);
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            prim.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            warn(where + ": mode " + std::to_string(prim.mode) + " is not triangles, skipped");
            ++skipped_primitives;
            return;
        }
        auto attribute = [&](const std::string& name) {
            auto it = prim.attributes.find(name);
            return it == prim.attributes.end() ? -1 : it->second;
        };
        const int pos_acc = attribute("POSITION");
        if (pos_acc < 0) fail(where + ": no POSITION attribute");
        Mesh mesh;
        mesh.name = src.name.empty() ? "mesh " + std::to_string(mesh_index) : src.name;
        if (src.primitives.size() > 1) mesh.name += "/" + std::to_string(prim_index);
        mesh.material = material_for(prim.material, where);
        const UvMapping& uvmap = uv_mappings[mesh.material];

        const std::vector<float> p = read_float_accessor(model, pos_acc, 3, file, where + " POSITION");
        const size_t n = p.size() / 3;
        auto read_attr = [&](const std::string& name, int comps) {
            const int acc = attribute(name);
            if (acc < 0) return std::vector<float>{};
            std::vector<float> v = read_float_accessor(model, acc, comps, file, where + " " + name);
            if (v.size() != n * comps)
                fail(where + " " + name + ": accessor " + std::to_string(acc) + " count differs from POSITION");
            return v;
        };
        const std::vector<float> nrm = read_attr("NORMAL", 3);
        const std::vector<float> uv = read_attr("TEXCOORD_" + std::to_string(uvmap.texcoord), 2);
        const std::vector<float> pivot = read_attr("_WIND_PIVOT", 3);
        const std::vector<float> wind = read_attr("_WIND_PARAMS", 3);

        std::vector<uint32_t> idx;
        if (prim.indices >= 0) {
            idx = read_index_accessor(model, prim.indices, file, where + " indices");
            for (uint32_t i : idx)
                if (i >= n)
                    fail(where + " indices: accessor " + std::to_string(prim.indices) + ": index " + std::to_string(i) +
                         " out of range (" + std::to_string(n) + " vertices)");
        } else {
            idx.resize(n);
            for (size_t i = 0; i < n; ++i)
                idx[i] = static_cast<uint32_t>(i);
        }
        mesh.indices = to_triangle_list(prim.mode, idx);
        if (mesh.indices.empty()) {
            warn(where + ": no triangles, skipped");
            ++skipped_primitives;
            return;
        }
        // A mirroring transform flips the winding; swap two corners to keep fronts front.
        if (glm::determinant(glm::mat3(world)) < 0.0f)
            for (size_t t = 0; t < mesh.indices.size(); t += 3)
                std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);

        const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
        mesh.positions.resize(n);
        for (size_t i = 0; i < n; ++i)
            mesh.positions[i] = glm::vec3(world * glm::vec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0f));
        if (!nrm.empty()) {
            mesh.normals.resize(n);
            for (size_t i = 0; i < n; ++i) {
                const glm::vec3 v = normal_matrix * glm::vec3(nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]);
                const float len = glm::length(v);
                mesh.normals[i] = len > 0.0f ? v / len : glm::vec3(0, 1, 0);
            }
        } else {
            mesh.normals = generate_normals(mesh.positions, mesh.indices);
        }
        if (!uv.empty()) {
            mesh.uvs.resize(n);
            for (size_t i = 0; i < n; ++i)
                mesh.uvs[i] = glm::vec2(uvmap.transform * glm::vec3(uv[2 * i], uv[2 * i + 1], 1.0f));
        } else if (scene.materials[mesh.material].base_color_texture >= 0) {
            warn(where + ": textured material without TEXCOORD_" + std::to_string(uvmap.texcoord) +
                 ", texture ignored");
        }
        if (!pivot.empty() && !wind.empty()) {
            mesh.wind.resize(n);
            for (size_t i = 0; i < n; ++i)
                mesh.wind[i] = {glm::vec3(world * glm::vec4(pivot[3 * i], pivot[3 * i + 1], pivot[3 * i + 2], 1.0f)),
                                wind[3 * i], wind[3 * i + 1], wind[3 * i + 2]};
        }
        if (src.extras.IsObject()) {
            const tinygltf::Value& casts = src.extras.Get("komorebi_casts");
            const tinygltf::Value& receives = src.extras.Get("komorebi_receives");
            if (casts.IsBool()) mesh.casts = casts.Get<bool>();
            if (receives.IsBool()) mesh.receives = receives.Get<bool>();
        }
        scene.meshes.push_back(std::move(mesh));
    }

    static std::vector<glm::vec3> generate_normals(const std::vector<glm::vec3>& pos,
                                                   const std::vector<uint32_t>& idx) {
        std::vector<glm::vec3> nrm(pos.size(), glm::vec3(0.0f));
        for (size_t t = 0; t + 2 < idx.size(); t += 3) {
            // Unnormalised cross product: area-weighted accumulation.
            const glm::vec3 f = glm::cross(pos[idx[t + 1]] - pos[idx[t]], pos[idx[t + 2]] - pos[idx[t]]);
            for (int k = 0; k < 3; ++k)
                nrm[idx[t + k]] += f;
        }
        for (glm::vec3& v : nrm)
            v = glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0, 1, 0);
        return nrm;
    }

    static glm::mat4 local_matrix(const tinygltf::Node& node) {
        if (node.matrix.size() == 16) {
            glm::dmat4 m = glm::make_mat4(node.matrix.data()); // glTF matrices are column-major
            return glm::mat4(m);
        }
        glm::mat4 m(1.0f);
        if (node.translation.size() == 3)
            m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
        if (node.rotation.size() == 4) // glTF stores x, y, z, w
            m *= glm::mat4_cast(
                glm::normalize(glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                                         static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]))));
        if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
        return m;
    }

    /// One placement of a mesh: a node's world matrix (times one EXT_mesh_gpu_instancing
    /// transform).
    struct Placement {
        int node;
        int mesh;
        glm::mat4 world;
    };
    std::vector<Placement> placements; ///< in traversal order

    /// EXT_mesh_gpu_instancing on `node`: its TRANSLATION / ROTATION / SCALE accessors as
    /// local matrices (empty without the extension).
    std::vector<glm::mat4> gpu_instances(const tinygltf::Node& node, int node_index) const {
        const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
        if (ext == node.extensions.end()) return {};
        const std::string where = "node " + std::to_string(node_index) + " EXT_mesh_gpu_instancing";
        const tinygltf::Value& attributes = ext->second.Get("attributes");
        if (!attributes.IsObject()) fail(where + ": no attributes");
        std::vector<float> trs[3];
        size_t count = 0;
        bool any = false;
        const char* names[3] = {"TRANSLATION", "ROTATION", "SCALE"};
        for (int k = 0; k < 3; ++k) {
            const tinygltf::Value& a = attributes.Get(names[k]);
            if (!a.IsInt()) continue;
            const int comps = k == 1 ? 4 : 3;
            trs[k] = read_float_accessor(model, a.GetNumberAsInt(), comps, file, where + " " + names[k]);
            const size_t n = trs[k].size() / size_t(comps);
            if (any && n != count)
                fail(where + ": " + names[k] + " has " + std::to_string(n) + " instances, the others " +
                     std::to_string(count));
            count = n, any = true;
        }
        if (!any) fail(where + ": none of TRANSLATION, ROTATION, SCALE");
        std::vector<glm::mat4> out(count, glm::mat4(1.0f));
        for (size_t i = 0; i < count; ++i) {
            glm::mat4& m = out[i];
            if (!trs[0].empty()) m = glm::translate(m, glm::make_vec3(&trs[0][3 * i]));
            if (!trs[1].empty()) {
                const glm::quat q(trs[1][4 * i + 3], trs[1][4 * i], trs[1][4 * i + 1], trs[1][4 * i + 2]);
                if (!(glm::length(q) > 0.0f)) fail(where + " ROTATION: instance " + std::to_string(i) + " is zero");
                m *= glm::mat4_cast(glm::normalize(q));
            }
            if (!trs[2].empty()) m = glm::scale(m, glm::make_vec3(&trs[2][3 * i]));
        }
        return out;
    }

    void visit(int node_index, const glm::mat4& parent, std::vector<int>& path) {
        if (node_index < 0 || static_cast<size_t>(node_index) >= model.nodes.size())
            fail("node " + std::to_string(node_index) + " out of range");
        if (std::find(path.begin(), path.end(), node_index) != path.end())
            fail("node " + std::to_string(node_index) + " is its own ancestor (cycle in the node hierarchy)");
        const tinygltf::Node& node = model.nodes[node_index];
        const glm::mat4 world = parent * local_matrix(node);
        if (node.mesh >= 0) {
            if (static_cast<size_t>(node.mesh) >= model.meshes.size())
                fail("node " + std::to_string(node_index) + ": mesh " + std::to_string(node.mesh) + " out of range");
            const std::vector<glm::mat4> instances = gpu_instances(node, node_index);
            if (instances.empty() && node.extensions.count("EXT_mesh_gpu_instancing") == 0)
                placements.push_back({node_index, node.mesh, world});
            for (const glm::mat4& local : instances)
                placements.push_back({node_index, node.mesh, world * local});
        }
        path.push_back(node_index);
        for (int child : node.children)
            visit(child, world, path);
        path.pop_back();
    }

    /// Turns the placements into meshes: one placed once into world space (as before
    /// instancing existed, so such files load as they did), one placed more often once in
    /// its own space with an Instance per placement.
    void convert_placements() {
        std::map<int, size_t> count;
        for (const Placement& p : placements)
            ++count[p.mesh];
        std::map<int, std::vector<size_t>> instanced; // mesh -> its scene meshes (one per primitive)
        for (const Placement& p : placements) {
            const size_t primitives = model.meshes[p.mesh].primitives.size();
            if (count[p.mesh] == 1) {
                for (size_t k = 0; k < primitives; ++k) {
                    try {
                        convert_primitive(p.world, p.mesh, k);
                    } catch (const std::bad_alloc&) {
                        out_of_memory(p.node, p.mesh, k);
                    }
                }
                continue;
            }
            auto [it, first] = instanced.try_emplace(p.mesh);
            if (first)
                for (size_t k = 0; k < primitives; ++k) {
                    const size_t before = scene.meshes.size();
                    convert_primitive(glm::mat4(1.0f), p.mesh, k);
                    if (scene.meshes.size() > before) {
                        it->second.push_back(before);
                        scene.meshes.back().instances.reserve(count[p.mesh]);
                    }
                }
            for (size_t m : it->second)
                scene.meshes[m].instances.push_back(Instance::from_matrix(p.world));
        }
    }

    std::vector<int> root_nodes() const {
        if (!model.scenes.empty()) {
            const int s = model.defaultScene >= 0 ? model.defaultScene : 0;
            if (static_cast<size_t>(s) >= model.scenes.size())
                fail("default scene " + std::to_string(s) + " out of range");
            return model.scenes[s].nodes;
        }
        std::vector<bool> is_child(model.nodes.size(), false);
        for (const tinygltf::Node& node : model.nodes)
            for (int c : node.children)
                if (c >= 0 && static_cast<size_t>(c) < is_child.size()) is_child[c] = true;
        std::vector<int> roots;
        for (size_t i = 0; i < model.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
        return roots;
    }
};

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    return s;
}

} // namespace

Scene load_gltf(const std::string& path, std::vector<std::string>* warnings, const GltfLoadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": file not found");
    char magic[4] = {};
    std::ifstream(path, std::ios::binary).read(magic, 4);
    const bool binary = std::string(magic, 4) == "glTF";

    tinygltf::Model model;
    tinygltf::TinyGLTF gltf;
    DecodeFailures failures;
    failures.model = &model;
    gltf.SetImageLoader(decode_image, &failures);
    gltf.SetFsCallbacks(
        {&tinygltf::FileExists, &tinygltf::ExpandFilePath, &read_whole_file, &tinygltf::WriteWholeFile, nullptr});
    std::string err, warn;
    const bool ok = binary ? load_glb(gltf, model, err, warn, path) : gltf.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok || !err.empty())
        throw InputError(path + ": " + (binary ? "invalid GLB: " : "invalid glTF: ") +
                         (err.empty() ? "parse failed" : trim(err)));

    Loader loader{path, model, warnings, options, std::move(failures), {}, {}, {}, -1, 0};
    std::istringstream lines(warn);
    // tinygltf's own warnings about missing images are re-reported per material.
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && line.find("Failed to load external 'uri'") == std::string::npos &&
            line.find("File not found") == std::string::npos)
            loader.warn(line);

    loader.convert_materials();
    std::vector<int> path_stack;
    for (int root : loader.root_nodes())
        loader.visit(root, glm::mat4(1.0f), path_stack);
    loader.convert_placements();
    if (loader.scene.meshes.empty())
        loader.fail(model.meshes.empty()        ? "no meshes"
                    : loader.skipped_primitives ? "no triangle meshes (only points or lines)"
                                                : "no meshes in the scene's nodes");
    if (options.derive_wind) {
        std::vector<std::string> notes;
        derive_wind(loader.scene, &notes);
        for (const std::string& note : notes)
            loader.warn(note + " (GltfLoadOptions::derive_wind = false loads trees without wind)");
    }
    return std::move(loader.scene);
}

} // namespace kmr::scene
