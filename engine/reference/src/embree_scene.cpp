// Building the Embree scene and tracing one transmittance ray through every surface.
#include "impl.hpp"
#include "komorebi/base/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace kmr::reference {
namespace {

// Extends Embree's context with the running transmittance; Embree hands the filter the
// context pointer back, so the first member must be the RTCIntersectContext.
struct RayContext {
    RTCIntersectContext ctx;
    float transmittance;
    // BLEND hits seen so far. A ray through an edge or vertex shared by several triangles
    // of one mesh hits each of them at the same distance; that is one surface crossing.
    struct Seen {
        unsigned geom, instance; // instance: RTC_INVALID_GEOMETRY_ID for a mesh placed once
        float t;
    };
    std::array<Seen, 32> seen;
    unsigned seen_count;
    std::vector<Seen> more; // rays through very deep translucent stacks

    // Records a hit; false when it repeats a crossing already counted.
    bool first_crossing(unsigned geom, unsigned instance, float t) {
        const auto same = [&](const Seen& s) {
            return s.geom == geom && s.instance == instance && std::abs(s.t - t) <= 1e-6f * std::max(1.0f, t);
        };
        if (std::any_of(seen.begin(), seen.begin() + seen_count, same) || std::any_of(more.begin(), more.end(), same))
            return false;
        if (seen_count < seen.size())
            seen[seen_count++] = {geom, instance, t};
        else
            more.push_back({geom, instance, t});
        return true;
    }
};

// Called for every hit of a MASK or BLEND surface. Rejecting a hit (valid = 0) makes
// Embree keep traversing, so every surface along the ray is visited once; accepting it
// ends the ray as blocked.
void occlusion_filter(const RTCFilterFunctionNArguments* args) {
    const auto* geom = static_cast<const GeometryInfo*>(args->geometryUserPtr);
    auto* rc = reinterpret_cast<RayContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        const float a = geom->alpha(prim, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i));
        if (geom->mode == scene::AlphaMode::Mask) {
            if (a < geom->cutoff) args->valid[i] = 0; // cut out: the ray passes
        } else {
            const float t = RTCRayN_tfar(args->ray, args->N, i);
            if (rc->first_crossing(RTCHitN_geomID(args->hit, args->N, i), RTCHitN_instID(args->hit, args->N, i, 0), t))
                rc->transmittance *= 1.0f - std::clamp(a, 0.0f, 1.0f);
            if (rc->transmittance > 0.0f) args->valid[i] = 0;
        }
    }
}

void check_device(RTCDevice device, const char* call) {
    const RTCError err = rtcGetDeviceError(device);
    if (err != RTC_ERROR_NONE)
        throw RuntimeError(std::string("Embree: ") + call + " failed with error " +
                           std::to_string(static_cast<int>(err)));
}

} // namespace

float GeometryInfo::alpha(unsigned prim, float u, float v) const {
    float a = factor_alpha;
    if (texture && !uvs.empty()) {
        const uint32_t* tri = &indices[3 * static_cast<size_t>(prim)];
        const glm::vec2 uv = (1.0f - u - v) * uvs[tri[0]] + u * uvs[tri[1]] + v * uvs[tri[2]];
        // glTF: uv (0, 0) is the first texel's corner; bilinear with wrap repeat, as the
        // GPU's sampler (scene textures use LINEAR filtering and REPEAT), so that MASK
        // cut-outs agree texel edge for texel edge.
        const auto wrap = [](long t, uint32_t n) {
            const long m = t % static_cast<long>(n);
            return static_cast<size_t>(m < 0 ? m + static_cast<long>(n) : m);
        };
        const auto texel = [&](long x, long y) {
            return static_cast<float>(
                       texture->rgba[(wrap(y, texture->height) * texture->width + wrap(x, texture->width)) * 4 + 3]) /
                   255.0f;
        };
        const float fx = uv.x * static_cast<float>(texture->width) - 0.5f;
        const float fy = uv.y * static_cast<float>(texture->height) - 0.5f;
        const long x0 = static_cast<long>(std::floor(fx)), y0 = static_cast<long>(std::floor(fy));
        const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
        const float top = (1 - tx) * texel(x0, y0) + tx * texel(x0 + 1, y0);
        const float bottom = (1 - tx) * texel(x0, y0 + 1) + tx * texel(x0 + 1, y0 + 1);
        a *= (1 - ty) * top + ty * bottom;
    }
    return a;
}

ReferenceScene::Impl::~Impl() {
    if (scene) rtcReleaseScene(scene);
    for (RTCScene s : instanced)
        rtcReleaseScene(s);
    if (device) rtcReleaseDevice(device);
}

ReferenceScene::ReferenceScene(const scene::Scene& src) : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    s.device = rtcNewDevice(nullptr);
    if (!s.device) throw RuntimeError("Embree: rtcNewDevice failed");
    if (!rtcGetDeviceProperty(s.device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED))
        throw RuntimeError("Embree: this build lacks filter functions (needed for MASK/BLEND)");
    s.scene = rtcNewScene(s.device);
    // Robust (watertight) traversal: no ray slips between the two triangles of a quad.
    rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
    s.textures = src.textures;

    for (const scene::Mesh& mesh : src.meshes) {
        if (!mesh.casts || mesh.indices.size() < 3) continue;
        const std::string what = "mesh '" + mesh.name + "': ";
        if (mesh.material >= src.materials.size())
            throw InputError(what + "material index " + std::to_string(mesh.material) + " is out of range [0, " +
                             std::to_string(src.materials.size()) + ")");
        if (mesh.indices.size() % 3 != 0) throw InputError(what + "index count must be a multiple of 3");
        for (uint32_t idx : mesh.indices)
            if (idx >= mesh.positions.size())
                throw InputError(what + "vertex index " + std::to_string(idx) + " is out of range [0, " +
                                 std::to_string(mesh.positions.size()) + ")");
        const scene::Material& mat = src.materials[mesh.material];

        RTCGeometry g = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), mesh.positions.size()));
        auto* ib = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(uint32_t), mesh.indices.size() / 3));
        check_device(s.device, "rtcSetNewGeometryBuffer");
        std::memcpy(vb, mesh.positions.data(), mesh.positions.size() * 3 * sizeof(float));
        std::memcpy(ib, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));

        if (mat.alpha_mode != scene::AlphaMode::Opaque) {
            auto info = std::make_unique<GeometryInfo>();
            info->mode = mat.alpha_mode;
            info->cutoff = mat.alpha_cutoff;
            info->factor_alpha = mat.base_color_factor.a;
            const int32_t tex = mat.base_color_texture;
            if (tex >= 0 && static_cast<size_t>(tex) < s.textures.size() && mesh.uvs.size() == mesh.positions.size()) {
                const scene::Texture& t = s.textures[static_cast<size_t>(tex)];
                if (t.width > 0 && t.height > 0 && t.rgba.size() >= size_t{4} * t.width * t.height) {
                    info->texture = &t;
                    info->uvs = mesh.uvs;
                }
            }
            info->indices = mesh.indices;
            rtcSetGeometryUserData(g, info.get());
            rtcSetGeometryOccludedFilterFunction(g, occlusion_filter);
            s.geometries.push_back(std::move(info));
        }
        rtcCommitGeometry(g);
        check_device(s.device, "rtcCommitGeometry");
        if (mesh.instances.empty()) {
            rtcAttachGeometry(s.scene, g);
            rtcReleaseGeometry(g);
            continue;
        }
        // Instanced: the mesh once in a scene of its own, placed by one Embree instance per copy.
        RTCScene child = rtcNewScene(s.device);
        s.instanced.push_back(child);
        rtcSetSceneFlags(child, RTC_SCENE_FLAG_ROBUST);
        rtcAttachGeometry(child, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(child);
        for (const scene::Instance& at : mesh.instances) {
            RTCGeometry inst = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_INSTANCE);
            rtcSetGeometryInstancedScene(inst, child);
            rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_ROW_MAJOR, &at.rows[0].x);
            rtcCommitGeometry(inst);
            rtcAttachGeometry(s.scene, inst);
            rtcReleaseGeometry(inst);
        }
        check_device(s.device, "rtcCommitGeometry (instances)");
    }
    // Default build quality: no spatial splits, so each triangle is reported once per ray.
    rtcCommitScene(s.scene);
    check_device(s.device, "rtcCommitScene");
}

ReferenceScene::~ReferenceScene() = default;
ReferenceScene::ReferenceScene(ReferenceScene&&) noexcept = default;
ReferenceScene& ReferenceScene::operator=(ReferenceScene&&) noexcept = default;

float ReferenceScene::transmittance(const glm::dvec3& origin, const glm::dvec3& dir) const {
    RayContext rc;
    rtcInitIntersectContext(&rc.ctx);
    rc.transmittance = 1.0f;
    rc.seen_count = 0;
    RTCRay ray{};
    ray.org_x = static_cast<float>(origin.x);
    ray.org_y = static_cast<float>(origin.y);
    ray.org_z = static_cast<float>(origin.z);
    ray.dir_x = static_cast<float>(dir.x);
    ray.dir_y = static_cast<float>(dir.y);
    ray.dir_z = static_cast<float>(dir.z);
    ray.tnear = 0.0f;
    ray.tfar = std::numeric_limits<float>::infinity();
    ray.mask = 0xFFFFFFFFu;
    rtcOccluded1(impl_->scene, &rc.ctx, &ray);
    // An accepted hit (opaque, mask above cutoff, or blend down to 0) sets tfar = -inf.
    return ray.tfar == -std::numeric_limits<float>::infinity() ? 0.0f : rc.transmittance;
}

} // namespace kmr::reference
