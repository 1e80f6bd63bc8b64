#include "sweep.hpp"

#include <cstdio>

namespace kmr::bench {

void MethodVariant::apply(DappledSettings& s) const {
    s.method = kernel;
    if (rank > 0) s.separable.rank = rank;
    if (layers > 0) s.layers = layers;
    if (pcss_taps > 0) s.pcss = {16, pcss_taps};
}

std::vector<MethodVariant> method_variants(bool quick, const std::string& slice) {
    // Each slice sweeps the knob it is about and keeps a representative value of the
    // others, so the full run stays near an hour on 2 cores (separable k = 1..8 and layered
    // K = 1..8 in full only where they matter: shapes and stacked plates).
    using Ints = std::vector<int>;
    const Ints all{1, 2, 3, 4, 5, 6, 7, 8};
    Ints ranks{4}, slabs{4}, taps{32};
    if (quick)
        ranks = {2}, slabs = {2}, taps = {16, 32, 64};
    else if (slice == "radius")
        ranks = {1, 2, 4, 8}, slabs = {1, 4, 8}, taps = {16, 32, 64};
    else if (slice == "size")
        taps = {16, 32, 64};
    else if (slice == "shape")
        ranks = all;
    else if (slice == "stacked")
        slabs = all;

    std::vector<MethodVariant> v{{"auto", "auto", "", KernelMethod::Auto}};
    for (const KernelMethodInfo& m : kernel_methods()) {
        const std::string name = m.name;
        auto knob = [&](const Ints& values, const char* label, const char* param, int MethodVariant::*field) {
            for (int n : values) {
                MethodVariant x{name + label + std::to_string(n), name, param + std::to_string(n), m.method};
                x.*field = n;
                v.push_back(x);
            }
        };
        switch (m.method) {
        case KernelMethod::Separable:
            knob(ranks, ".k", "k=", &MethodVariant::rank);
            break;
        case KernelMethod::Layered:
            knob(slabs, ".K", "K=", &MethodVariant::layers);
            break;
        case KernelMethod::Pcss:
            knob(taps, "", "taps=", &MethodVariant::pcss_taps);
            break;
        // V = T: the skip rule's method, exact only under half a texel, which no setting of
        // the sweep has (its row is in --only skip).
        case KernelMethod::Hard:
            break;
        default:
            v.push_back({name, name, "", m.method});
        }
    }
    return v;
}

const char* scene_name(SceneKind kind) {
    switch (kind) {
    case SceneKind::Pinhole:
        return "pinhole_plate";
    case SceneKind::RandomPlate:
        return "random_plate";
    case SceneKind::Stacked:
        return "stacked_plates";
    case SceneKind::Tree:
        return "tree";
    }
    return "?";
}

const char* shape_name(SunShape shape) {
    switch (shape) {
    case SunShape::Disk:
        return "disk";
    case SunShape::LimbDarkened:
        return "limb";
    case SunShape::Eclipse:
        return "eclipse";
    case SunShape::Star:
        return "star";
    }
    return "?";
}

std::string Setting::key() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s/%s/%u/r%g/e%g/a%g/%s", slice.c_str(), scene_name(scene), map_size, radius_texels,
                  elevation_deg, azimuth_deg, shape_name(shape));
    return buf;
}

std::vector<Setting> slices(bool quick) {
    std::vector<Setting> out;
    auto add = [&](const char* slice, SceneKind scene, uint32_t size, double r, double e, SunShape shape) {
        Setting s;
        s.slice = slice;
        s.scene = scene;
        s.map_size = size;
        s.radius_texels = r;
        s.elevation_deg = e;
        s.shape = shape;
        out.push_back(s);
    };
    using enum SceneKind;
    using enum SunShape;
    if (quick) {
        for (double r : {2.0, 8.0})
            add("radius", RandomPlate, 256, r, 90, Disk);
        for (uint32_t n : {256u, 512u})
            add("size", RandomPlate, n, 4, 90, Disk);
        for (double e : {30.0, 90.0})
            add("thesis", Tree, 256, 8, e, Disk);
        for (SunShape s : {Disk, LimbDarkened, Eclipse, Star})
            add("shape", Pinhole, 256, 4, 60, s);
        add("stacked", Stacked, 256, 4, 90, Disk);
        return out;
    }
    for (double r : {1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0})
        add("radius", RandomPlate, 1024, r, 90, Disk);
    for (uint32_t n : {256u, 512u, 1024u, 2048u, 4096u})
        add("size", RandomPlate, n, 16, 90, Disk);
    for (uint32_t n : {512u, 1024u})
        for (double e : {15.0, 30.0, 45.0, 60.0, 90.0})
            add("thesis", Tree, n, 8, e, Disk);
    for (SunShape s : {Disk, LimbDarkened, Eclipse, Star})
        add("shape", Pinhole, 1024, 16, 60, s);
    for (double e : {90.0, 45.0})
        add("stacked", Stacked, 1024, 8, e, Disk);
    for (double r : {4.0, 16.0, 64.0})
        add("radius", Pinhole, 1024, r, 90, Disk);
    return out;
}

FrameSetting frame_setting(bool quick) {
    FrameSetting f;
    if (quick) f.view_width = 320, f.view_height = 180, f.map_size = 512;
    return f;
}

} // namespace kmr::bench
