#pragma once
// What komorebi-bench measures: the method variants and the slices of the
// method x map size x kernel radius x elevation x shape x scene cross product.
// The whole product is ~10^4 runs of seconds each on a CPU device, so the sweep is a set
// of slices, each varying one or two axes around a fixed setting (see slices()).

#include "frame/dappled_light.hpp"
#include "komorebi/sun/shape.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace kmr::bench {

/// One way to compute V: a module method with its parameters, or the PCSS baseline.
struct MethodVariant {
    std::string name;                        ///< unique label, e.g. "sat", "pcss32", "separable.k4"
    std::string family;                      ///< "brute", "sat", "auto", "pcss", "separable", "layered"
    std::string params;                      ///< e.g. "taps=32", "k=4"; empty when none
    KernelMethod kernel = KernelMethod::Sat; ///< what DappledLight runs
    int pcss_taps = 0;                       ///< PCSS filtering taps
    int rank = 0;                            ///< separable rank k
    int layers = 0;                          ///< layered slab count K

    /// Writes the method (and its rank or slab count) into `settings`.
    void apply(DappledSettings& settings) const;
};

/// The variants a slice runs: auto and every registered method (settings.hpp) but
/// hard, the ones with a knob once per value (separable ranks, layered slab counts, PCSS
/// tap counts; all of them where the slice is about them).
std::vector<MethodVariant> method_variants(bool quick, const std::string& slice);

/// The fixed scenes (benchmarks/src/scenes.hpp builds them).
enum class SceneKind { Pinhole, RandomPlate, Stacked, Tree };
const char* scene_name(SceneKind kind);

/// The sun shapes of the sweep.
enum class SunShape { Disk, LimbDarkened, Eclipse, Star };
const char* shape_name(SunShape shape);

/// Everything but the method: one reference map and one scene upload serve every method.
struct Setting {
    std::string slice; ///< which slice it belongs to ("radius", "size", ...)
    SceneKind scene = SceneKind::RandomPlate;
    uint32_t map_size = 1024;  ///< sun-map texels on the longer side (forced)
    double radius_texels = 16; ///< wanted kernel radius at the key occluder
    double elevation_deg = 90;
    double azimuth_deg = 180;
    SunShape shape = SunShape::Disk;

    /// "radius/random_plate/1024/r16/e90/disk": unique, used as the reference cache key.
    std::string key() const;
};

/// How many frames to time.
struct FrameCounts {
    int warmup = 3;
    int frames = 20;
    /// A run whose first frame's kernel takes longer than budget_ms / frames keeps only
    /// budget_ms / (first frame) frames, never fewer than min_frames (brute at large radii,
    /// every method at 4096^2 on a CPU device).
    double budget_ms = 20000;
    int min_frames = 5;
    /// A first frame slower than this gets only slow_frames timed frames.
    double slow_frame_ms = 8000;
    int slow_frames = 2;
};

/// The slices. Full mode:
///   radius:  random 30 %-open plate and pinhole plate, 1024^2, disk, e = 90, r = 1..64
///            (brute skipped at r = 64 and 4096^2: minutes a frame on a CPU device)
///   size:    random plate, r = 16, disk, e = 90, 256^2 .. 4096^2
///   thesis:  procedural maple, r = 8 (the thesis's 16 x 16 sun image), 512^2 and 1024^2,
///            e = 15, 30, 45, 60, 90 (the thesis's table 4.2)
///   shape:   pinhole plate, 1024^2, r = 16, e = 60, disk / limb-darkened / eclipse / star
///   stacked: two plates (r and 2r), 1024^2, r = 8, e = 90 and 45
/// Quick mode keeps two points of each slice at 256^2-512^2 and small radii.
std::vector<Setting> slices(bool quick);

/// The whole-frame measurement: the sample garden at view size with a forced sun map.
struct FrameSetting {
    uint32_t view_width = 1280, view_height = 720;
    uint32_t map_size = 2048;
    double elevation_deg = 60, azimuth_deg = 180;
};
FrameSetting frame_setting(bool quick);

} // namespace kmr::bench
