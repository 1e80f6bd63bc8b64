#include "casters/gpu_scene.hpp"

#include "casters/surface_lods.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <utility>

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

/// Interleaves the low 16 bits of x and z (a Morton code): instances sorted by it lie
/// near each other in the buffer when they stand near each other, so a level's or a
/// view's culling leaves few, long runs.
uint32_t morton(uint32_t x, uint32_t z) {
    auto spread = [](uint32_t v) {
        v &= 0xffff;
        v = (v | (v << 8)) & 0x00ff00ff;
        v = (v | (v << 4)) & 0x0f0f0f0f;
        v = (v | (v << 2)) & 0x33333333;
        return (v | (v << 1)) & 0x55555555;
    };
    return spread(x) | (spread(z) << 1);
}

/// `placements` in Morton order of their bounds' centres over `area`.
std::vector<uint32_t> spatial_order(std::span<const scene::Instance> placements, const scene::Bounds& local,
                                    const scene::Bounds& area) {
    std::vector<std::pair<uint32_t, uint32_t>> keyed(placements.size());
    const glm::vec2 lo(area.min.x, area.min.z), size = glm::max(glm::vec2(area.max.x, area.max.z) - lo, 1e-6f);
    for (uint32_t i = 0; i < placements.size(); ++i) {
        const scene::Bounds b = placements[i].apply(local);
        const glm::vec2 c = (glm::vec2(b.min.x + b.max.x, b.min.z + b.max.z) * 0.5f - lo) / size;
        const glm::uvec2 cell(glm::clamp(c, 0.0f, 1.0f) * 65535.0f);
        keyed[i] = {morton(cell.x, cell.y), i};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<uint32_t> order(keyed.size());
    for (size_t i = 0; i < keyed.size(); ++i)
        order[i] = keyed[i].second;
    return order;
}

/// Appends `mesh`'s vertices, positions and pivots relative to `origin`.
} // namespace

std::vector<GpuVertex> vertex_records(const scene::Mesh& mesh, glm::dvec3 origin) {
    std::vector<GpuVertex> out;
    out.reserve(mesh.positions.size());
    if (!mesh.instances.empty()) origin = glm::dvec3(0.0); // an instanced mesh keeps its own space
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
        out.push_back(v);
    }
    return out;
}

namespace {

void append_vertices(std::vector<GpuVertex>& out, const scene::Mesh& mesh, glm::dvec3 origin) {
    const std::vector<GpuVertex> records = vertex_records(mesh, origin);
    out.insert(out.end(), records.begin(), records.end());
}

} // namespace

GpuInstance gpu_instance(const scene::Instance& at, glm::dvec3 origin) {
    GpuInstance g{{at.rows[0], at.rows[1], at.rows[2]}, instance_wind_phase(glm::dvec3(at.translation()))};
    for (int r = 0; r < 3; ++r)
        g.rows[r].w = float(double(at.rows[r].w) - origin[r]);
    return g;
}

std::vector<VkVertexInputBindingDescription> caster_vertex_bindings() {
    return {{0, sizeof(GpuVertex), VK_VERTEX_INPUT_RATE_VERTEX},
            {1, sizeof(GpuInstance), VK_VERTEX_INPUT_RATE_INSTANCE}};
}

std::vector<VkVertexInputAttributeDescription> caster_vertex_attributes(bool with_normal) {
    std::vector<VkVertexInputAttributeDescription> a = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, position)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(GpuVertex, uv)},
        {3, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, pivot)},
        {4, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, wind)}};
    if (with_normal) a.push_back({1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(GpuVertex, normal)});
    for (uint32_t row = 0; row < 3; ++row)
        a.push_back({5 + row, 1, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(row * sizeof(glm::vec4))});
    a.push_back({8, 1, VK_FORMAT_R32_SFLOAT, offsetof(GpuInstance, wind_phase)});
    return a;
}

float instance_wind_phase(glm::dvec3 t) {
    const double mix = t.x * 0.7548776662466927 + t.z * 0.5698402909980532;
    return float(mix - std::floor(mix));
}

GpuScene::GpuScene(const vk::Context& ctx, const scene::Scene& scene, glm::dvec3 origin)
    : ctx_(ctx), origin_(origin), area_(scene.bounds()), caster_bounds_(scene.caster_bounds()) {
    std::vector<GpuVertex> vertices;
    std::vector<uint32_t> indices;
    std::vector<GpuInstance> instances;
    // The whole vertex, index and instance data at once: an out-of-memory names what and how much.
    // The levels of detail add at most 1/4 + 1/16 + 1/64 of a mesh's vertices and indices.
    size_t vertex_count = 0, index_count = 0, instance_count = 0;
    for (const scene::Mesh& mesh : scene.meshes)
        if (!mesh.indices.empty())
            vertex_count += mesh.positions.size(), index_count += mesh.indices.size(), instance_count += mesh.copies();
    vertex_count += vertex_count / 3, index_count += index_count / 3;
    try {
        vertices.reserve(vertex_count);
        indices.reserve(index_count);
        instances.reserve(instance_count);
        summary_.meshes.reserve(scene.meshes.size());
    } catch (const std::bad_alloc&) {
        throw RuntimeError("uploading the casters: out of host memory staging " + std::to_string(vertex_count) +
                           " vertices, " + std::to_string(index_count) + " indices and " +
                           std::to_string(instance_count) + " instances (" +
                           std::to_string((vertex_count * sizeof(GpuVertex) + index_count * sizeof(uint32_t) +
                                           instance_count * sizeof(GpuInstance)) >>
                                          20) +
                           " MiB) of " + std::to_string(scene.meshes.size()) + " meshes");
    }
    for (const scene::Mesh& mesh : scene.meshes) {
        draw_of_mesh_.push_back(mesh.indices.empty() ? -1 : int32_t(draws_.size()));
        if (mesh.indices.empty()) continue;
        if (mesh.material >= scene.materials.size())
            throw InputError("mesh '" + mesh.name + "' refers to material " + std::to_string(mesh.material) + " of " +
                             std::to_string(scene.materials.size()));
        GpuDraw draw;
        draw.first_instance = static_cast<uint32_t>(instances.size());
        draw.instance_count = static_cast<uint32_t>(mesh.copies());
        const scene::Material& m = scene.materials[mesh.material];
        draw.material = material_of(m);
        draw.texture = m.base_color_texture;
        if (draw.texture >= static_cast<int32_t>(scene.textures.size())) {
            draw.texture = -1;
            draw.material.has_texture = 0;
        }
        draw.casts = mesh.casts;
        draw.receives = mesh.receives;
        draw.moves = !mesh.wind.empty();
        SceneSummary::Mesh summary;
        summary.casts = mesh.casts;
        summary.moves = draw.moves;
        summary.first_instance = draw.first_instance;
        const scene::Bounds local = mesh.local_bounds();
        // Placed once: world-space vertices relative to the origin, the identity instance.
        // Instanced: the mesh's own vertices, the translations relative to the origin.
        const glm::dvec3 vertex_origin = mesh.instances.empty() ? origin : glm::dvec3(0.0);
        if (mesh.instances.empty()) {
            instances.push_back({{glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0)}, 0.0f});
            draw.bounds = local;
        } else {
            summary.instances.reserve(mesh.instances.size());
            for (uint32_t i : spatial_order(mesh.instances, local, area_)) {
                instances.push_back(gpu_instance(mesh.instances[i], origin));
                summary.instances.push_back(mesh.instances[i].apply(local));
                draw.bounds.extend(summary.instances.back());
            }
        }
        summary.bounds = draw.bounds;
        // The mesh, then a crown of cards' thinned levels (each its own vertices and indices)
        // or a surface's simplified ones (indices into the mesh's vertices).
        const std::optional<float> side = card_side(mesh, m);
        const std::vector<SurfaceLod> surface = side ? std::vector<SurfaceLod>{} : simplified_levels(mesh, m);
        draw.lod_count = side ? kCardLods : uint32_t(1 + surface.size());
        summary.card_side = side.value_or(0.0f);
        summary.lods = draw.lod_count;
        for (uint32_t level = 0; level < draw.lod_count && !side; ++level) {
            const std::vector<uint32_t>& lod = level == 0 ? mesh.indices : surface[level - 1].indices;
            draw.lods[level] = {static_cast<uint32_t>(indices.size()), static_cast<uint32_t>(lod.size()),
                                static_cast<int32_t>(vertices.size())};
            summary.lod_triangles[level] = uint32_t(lod.size() / 3);
            summary.surface_error[level] = level == 0 ? 0.0f : surface[level - 1].error;
            for (uint32_t idx : lod) {
                if (idx >= mesh.positions.size())
                    throw InputError("mesh '" + mesh.name + "': index " + std::to_string(idx) + " out of range");
                indices.push_back(idx);
            }
        }
        if (!side) append_vertices(vertices, mesh, vertex_origin);
        std::array<float, kCardLods> growths{}; // the thinned levels' calibrated growths
        for (uint32_t level = 0; level < draw.lod_count && side; ++level) {
            const scene::Texture* texture = draw.texture >= 0 ? &scene.textures[size_t(draw.texture)] : nullptr;
            if (level == 1) growths = calibrated_growths(mesh, m, texture);
            const scene::Mesh thinned = level == 0 ? scene::Mesh{} : thinned_cards(mesh, level, growths[level]);
            const scene::Mesh& lod = level == 0 ? mesh : thinned;
            draw.lods[level] = {static_cast<uint32_t>(indices.size()), static_cast<uint32_t>(lod.indices.size()),
                                static_cast<int32_t>(vertices.size())};
            summary.lod_triangles[level] = uint32_t(lod.indices.size() / 3);
            append_vertices(vertices, lod, vertex_origin);
            for (uint32_t idx : lod.indices) {
                if (idx >= lod.positions.size())
                    throw InputError("mesh '" + mesh.name + "': index " + std::to_string(idx) + " out of range");
                indices.push_back(idx);
            }
        }
        local_.push_back(local);
        all_draws_.push_back({uint32_t(draws_.size()), draw.first_instance, draw.instance_count});
        draws_.push_back(draw);
        summary_.meshes.push_back(std::move(summary));
    }
    if (!vertices.empty()) {
        const VkDeviceSize vbytes = vertices.size() * sizeof(GpuVertex);
        const VkDeviceSize ibytes = indices.size() * sizeof(uint32_t);
        vertices_ = vk::Buffer(ctx, {vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     false, "scene.vertices"});
        indices_ = vk::Buffer(
            ctx, {ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, "scene.indices"});
        const VkDeviceSize nbytes = instances.size() * sizeof(GpuInstance);
        instances_ = vk::Buffer(ctx, {nbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                      false, "scene.instances"});
        vk::upload_buffer(ctx, vertices_, vertices.data(), vbytes);
        vk::upload_buffer(ctx, indices_, indices.data(), ibytes);
        vk::upload_buffer(ctx, instances_, instances.data(), nbytes);
        device_bytes_ += vbytes + ibytes + nbytes;
    }
    for (const scene::Texture& t : scene.textures) {
        if (t.width == 0 || t.height == 0 || t.rgba.size() != size_t(t.width) * t.height * 4)
            throw InputError("texture '" + t.name + "' has inconsistent size");
        textures_.push_back(upload_texture(ctx, t.width, t.height, t.rgba.data(), "texture." + t.name));
        device_bytes_ += t.rgba.size();
    }
    summary_.origin = origin_;
    summary_.casters = caster_bounds_;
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

size_t GpuScene::draw_of(size_t mesh, const std::string& what) const {
    if (mesh >= draw_of_mesh_.size())
        throw InputError(what + " is out of range (the scene has " + std::to_string(draw_of_mesh_.size()) + " meshes)");
    if (draw_of_mesh_[mesh] < 0) throw InputError(what + " has no triangles");
    return size_t(draw_of_mesh_[mesh]);
}

size_t GpuScene::instanced_draw(size_t mesh, const std::string& what) const {
    const size_t d = draw_of(mesh, what);
    if (summary_.meshes[d].instances.empty())
        throw InputError(what + " is placed once (stored in world space): give it instances in set_casters");
    return d;
}

void GpuScene::update_caster_bounds() {
    caster_bounds_ = {};
    for (const GpuDraw& g : draws_)
        if (g.casts) caster_bounds_.extend(g.bounds);
    summary_.casters = caster_bounds_;
}

void GpuScene::use_host_instances(size_t mesh, VkBuffer buffer, VkDeviceSize offset,
                                  std::span<const scene::Bounds> bounds) {
    const std::string what = "use_host_instances: mesh " + std::to_string(mesh);
    const size_t d = instanced_draw(mesh, what);
    if (buffer == VK_NULL_HANDLE) throw InputError(what + ": the instance buffer is null");
    if (bounds.empty())
        throw InputError(what + ": no copies (a mesh drawn nowhere: give it no instances in set_casters)");
    GpuDraw& draw = draws_[d];
    SceneSummary::Mesh& summary = summary_.meshes[d];
    draw.host_instances = buffer;
    draw.host_offset = offset;
    draw.first_instance = summary.first_instance = 0;
    draw.instance_count = uint32_t(bounds.size());
    summary.instances.assign(bounds.begin(), bounds.end());
    draw.bounds = {};
    for (const scene::Bounds& b : bounds)
        draw.bounds.extend(b);
    summary.bounds = draw.bounds;
    all_draws_[d] = {uint32_t(d), 0, draw.instance_count};
    update_caster_bounds();
}

void GpuScene::use_host_vertices(size_t mesh, VkBuffer buffer, VkDeviceSize offset, float reach) {
    const std::string what = "use_host_vertices: mesh " + std::to_string(mesh);
    const size_t d = draw_of(mesh, what);
    if (buffer == VK_NULL_HANDLE) throw InputError(what + ": the vertex buffer is null");
    if (!(reach >= 0.0f)) throw InputError(what + ": reach " + std::to_string(reach) + " is not >= 0 metres");
    GpuDraw& draw = draws_[d];
    SceneSummary::Mesh& summary = summary_.meshes[d];
    draw.host_vertices = buffer;
    draw.host_vertex_offset = offset;
    draw.lods[0].vertex_offset = 0;    // the host's buffer starts at the mesh's first vertex
    draw.lod_count = summary.lods = 1; // its thinned levels would be the module's own vertices
    draw.moves = summary.moves = true;
    const glm::vec3 margin(reach);
    auto widen = [&](scene::Bounds& b) { b = {b.min - margin, b.max + margin}; };
    widen(draw.bounds);
    widen(summary.bounds);
    for (scene::Bounds& b : summary.instances)
        widen(b);
    update_caster_bounds();
}

void GpuScene::set_instances(size_t mesh, std::span<const scene::Instance> placements) {
    const std::string what = "set_instances: mesh " + std::to_string(mesh);
    const size_t d = instanced_draw(mesh, what);
    GpuDraw& draw = draws_[d];
    SceneSummary::Mesh& summary = summary_.meshes[d];
    if (draw.host_instances != VK_NULL_HANDLE)
        throw InputError(what + " draws from the host's instance buffer: update that, then use_host_instances");
    if (placements.size() != draw.instance_count)
        throw InputError(what + " has " + std::to_string(draw.instance_count) + " copies, not " +
                         std::to_string(placements.size()));
    std::vector<GpuInstance> rows;
    rows.reserve(placements.size());
    draw.bounds = {};
    summary.instances.clear();
    for (uint32_t i : spatial_order(placements, local_[d], area_)) {
        rows.push_back(gpu_instance(placements[i], origin_));
        summary.instances.push_back(placements[i].apply(local_[d]));
        draw.bounds.extend(summary.instances.back());
    }
    summary.bounds = draw.bounds;
    vk::upload_buffer(ctx_, instances_, rows.data(), rows.size() * sizeof(GpuInstance),
                      draw.first_instance * sizeof(GpuInstance));
    update_caster_bounds();
}

VkImageView GpuScene::texture_view(int32_t index) const {
    if (index < 0 || index >= static_cast<int32_t>(textures_.size())) return white_.view();
    return textures_[index].view();
}

} // namespace kmr
