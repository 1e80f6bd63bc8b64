#include "frame/gpu_scene.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

#include <new>

namespace kmr {

namespace {

const vk::ImageState kSampledAnywhere{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                      VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                      VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

vk::Image upload_texture(const vk::Context& ctx, uint32_t w, uint32_t h, const uint8_t* rgba, const std::string& name) {
    vk::Image image(
        ctx, {w, h, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1, name});
    vk::upload_image(ctx, image, rgba, kSampledAnywhere);
    return image;
}

GpuMaterial material_of(const scene::Material& m) {
    GpuMaterial g;
    g.alpha_mode = m.alpha_mode == scene::AlphaMode::Opaque ? 0.f : m.alpha_mode == scene::AlphaMode::Mask ? 1.f : 2.f;
    g.alpha_cutoff = m.alpha_cutoff;
    g.base_alpha = m.base_color_factor.a;
    g.has_texture = m.base_color_texture >= 0 ? 1.f : 0.f;
    g.base_color = m.base_color_factor;
    return g;
}

} // namespace

std::vector<VkVertexInputAttributeDescription> caster_vertex_attributes() {
    return {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, position)},
            {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(GpuVertex, uv)},
            {3, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, pivot)},
            {4, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, wind)}};
}

GpuScene::GpuScene(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin)
    : origin_(origin), caster_bounds_(scene.caster_bounds()) {
    std::vector<GpuVertex> vertices;
    std::vector<uint32_t> indices;
    // The whole vertex and index data at once: an out-of-memory names what and how much.
    size_t vertex_count = 0, index_count = 0;
    for (const scene::Mesh& mesh : scene.meshes)
        vertex_count += mesh.indices.empty() ? 0 : mesh.positions.size(), index_count += mesh.indices.size();
    try {
        vertices.reserve(vertex_count);
        indices.reserve(index_count);
    } catch (const std::bad_alloc&) {
        throw RuntimeError("uploading the casters: out of host memory staging " + std::to_string(vertex_count) +
                           " vertices and " + std::to_string(index_count) + " indices (" +
                           std::to_string((vertex_count * sizeof(GpuVertex) + index_count * sizeof(uint32_t)) >> 20) +
                           " MiB) of " + std::to_string(scene.meshes.size()) + " meshes");
    }
    for (const scene::Mesh& mesh : scene.meshes) {
        if (mesh.indices.empty()) continue;
        if (mesh.material >= scene.materials.size())
            throw InputError("mesh '" + mesh.name + "' refers to material " + std::to_string(mesh.material) + " of " +
                             std::to_string(scene.materials.size()));
        GpuDraw draw;
        draw.first_index = static_cast<uint32_t>(indices.size());
        draw.index_count = static_cast<uint32_t>(mesh.indices.size());
        draw.vertex_offset = static_cast<int32_t>(vertices.size());
        const scene::Material& m = scene.materials[mesh.material];
        draw.material = material_of(m);
        draw.texture = m.base_color_texture;
        if (draw.texture >= static_cast<int32_t>(scene.textures.size())) {
            draw.texture = -1;
            draw.material.has_texture = 0;
        }
        draw.casts = mesh.casts;
        draw.receives = mesh.receives;
        for (const glm::vec3& p : mesh.positions)
            draw.bounds.extend(p);
        draw.moves = !mesh.wind.empty();
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            GpuVertex v{};
            v.position = glm::vec3(glm::dvec3(mesh.positions[i]) - origin);
            v.normal = i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0, 1, 0);
            v.uv = i < mesh.uvs.size() ? mesh.uvs[i] : glm::vec2(0);
            if (i < mesh.wind.size()) {
                const scene::WindVertex& w = mesh.wind[i];
                v.pivot = glm::vec3(glm::dvec3(w.pivot) - origin);
                v.wind = {w.branch_weight, w.flutter_weight, w.phase};
            } else {
                v.pivot = v.position;
            }
            vertices.push_back(v);
        }
        for (uint32_t idx : mesh.indices) {
            if (idx >= mesh.positions.size())
                throw InputError("mesh '" + mesh.name + "': index " + std::to_string(idx) + " out of range");
            indices.push_back(idx);
        }
        all_draws_.push_back(uint32_t(draws_.size()));
        draws_.push_back(draw);
    }
    if (!vertices.empty()) {
        const VkDeviceSize vbytes = vertices.size() * sizeof(GpuVertex);
        const VkDeviceSize ibytes = indices.size() * sizeof(uint32_t);
        vertices_ = vk::Buffer(ctx, {vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     false, "scene.vertices"});
        indices_ = vk::Buffer(
            ctx, {ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, "scene.indices"});
        vk::upload_buffer(ctx, vertices_, vertices.data(), vbytes);
        vk::upload_buffer(ctx, indices_, indices.data(), ibytes);
    }
    for (const scene::Texture& t : scene.textures) {
        if (t.width == 0 || t.height == 0 || t.rgba.size() != size_t(t.width) * t.height * 4)
            throw InputError("texture '" + t.name + "' has inconsistent size");
        textures_.push_back(upload_texture(ctx, t.width, t.height, t.rgba.data(), "texture." + t.name));
    }
    summary_.origin = origin_;
    summary_.casters = caster_bounds_;
    for (const GpuDraw& d : draws_)
        summary_.meshes.push_back({d.bounds, d.casts, d.moves});
    const uint8_t white[4] = {255, 255, 255, 255};
    white_ = upload_texture(ctx, 1, 1, white, "texture.white");

    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.maxLod = 0.0f;
    VkSampler sampler = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateSampler(ctx.device(), &info, nullptr, &sampler));
    sampler_ = vk::UniqueSampler(ctx.device(), sampler);
}

VkImageView GpuScene::texture_view(int32_t index) const {
    if (index < 0 || index >= static_cast<int32_t>(textures_.size())) return white_.view();
    return textures_[index].view();
}

} // namespace kmr
