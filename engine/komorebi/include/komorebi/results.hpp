#pragma once
// What a frame gives back: each cascade level's light space and images, and the view's
// per-pixel mask. Handles are valid in the graph the frame was declared into.

#include "komorebi/gpu_types.hpp"
#include "komorebi/graph/handles.hpp"
#include "komorebi/settings.hpp"

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace kmr {

/// The sun map's orthographic frame: a grid of rays along L, one per texel. Lateral
/// coordinates (a, b) are metres along R and U from a local origin, depth d metres along L
/// (toward the sun). Texel (i, j) has its centre at a = a0 + (i + 1/2) s, b = b0 - (j + 1/2) s;
/// a0 and b0 are whole multiples of s from the origin (texel snapping: no swimming).
struct LightSpace {
    glm::dvec3 origin{0.0}; ///< local origin (world)
    glm::dvec3 R{1, 0, 0}, U{0, 0, -1}, L{0, 1, 0};
    double texel = 0.01;                 ///< s, metres per texel (square texels)
    double a0 = 0, b0 = 0;               ///< lateral position of the map's top-left corner
    uint32_t width = 1, height = 1;      ///< texels
    double d_min = 0, d_max = 1;         ///< depth range along L covering receivers and casters
    double max_kernel_radius_texels = 0; ///< t_max tan(alpha) / s over the receivers
    bool capped = false;                 ///< the wanted texel density exceeded max_map_size
    bool kernel_capped = false;          ///< the texel was coarsened to keep kernels <= max_kernel_radius
    uint32_t edge_texels = 0;            ///< texels added beyond the kernels' margin (a level's blend band)

    /// Light coordinates (a, b, d) of a world point.
    glm::dvec3 to_light(const glm::dvec3& world) const;
    /// Continuous texel coordinates (column, row) of lateral (a, b); texel centres at +1/2.
    glm::dvec2 to_texel(double a, double b) const;
    /// World point at lateral (a, b) and depth d.
    glm::dvec3 to_world(double a, double b, double d) const;
    /// Depth along L of the ground point (y = 0) on the ray through lateral (a, b).
    double ground_depth(double a, double b) const;
};

/// The sun as a frame sees it: the one sun state every result carries.
struct SunState {
    bool up = false;               ///< above the horizon and not fully eclipsed (else V = 0 everywhere)
    float scale = 0.0f;            ///< eclipse dimming: multiply the sun's irradiance by it (0 when down)
    glm::dvec3 direction{0, 1, 0}; ///< toward the sun, world space
};

/// layered: how the casters are sliced: slab k holds heights [lowest + k / per_metre, + 1 / per_metre).
struct SlabPlan {
    int count = 1;
    float lowest = 0.0f;    ///< metres above the ground
    float per_metre = 0.0f; ///< slabs per metre of height (0: one slab takes everything)
};

/// How a view level's receivers off the ground (a table top, a trunk) find V at their own
/// height: the chosen method's own evaluation, or the fall-back it names.
struct OffGroundKernel {
    int search_taps = 16; ///< blocker-search taps (pcss: PcssOptions::blocker_taps)
    int kernel_taps = 64; ///< filter taps (pcss: pcf_taps); 0: hard, T above the receiver at its own position
    /// Level 0's height slab maps (layered's): each slab above the receiver gets its own
    /// distance. The answer of sat, separable, brute and layered there.
    bool height_slabs = false;
    std::string name; ///< what the profile and the HUD show
};

/// A view level's sun-map texels by what its frame did with them (the level cache,
/// CascadeOptions::level_cache): drawn and filtered this frame, or taken from the cache.
struct LevelTexels {
    uint64_t rendered = 0; ///< drawn by its sun pass this frame
    uint64_t filtered = 0; ///< under its kernel this frame: the map (with `marked`, at most: its read tiles only)
    bool marked = false;   ///< the kernel ran on the tiles the view's pixels read only
    uint64_t kept = 0;     ///< taken from the level cache: no pass ran
    /// With wind, the level is computed anew every this many frames (CascadeOptions::
    /// wind_refresh); 0: its casters are drawn at rest (CascadeOptions::still_casters_from).
    uint32_t wind_refresh = 1;
};

/// One cascade level of a view: the receivers it serves and the ground texel it is fitted with.
struct CascadeLevel {
    GroundRect receivers;
    double ground_texel = 0.01; ///< metres per ground sample
    double distance = 0.0;      ///< metres from the eye it covers
    /// Metres along the longer light-space side of the largest window the level can take
    /// (whatever the camera's direction and position): what its texel is sized by, so that a
    /// walking or turning camera keeps it.
    double stable_extent = 0.0;
};

/// What one sun map's passes produced (a ground map's frame, or one level of a view).
struct DappledFrame {
    bool active = false;             ///< false: no passes, V = uniform_visibility everywhere
    SunState sun;                    ///< the sun this map was made for
    float uniform_visibility = 0.0f; ///< V everywhere when !active (0: sun down, 1: no caster)
    std::string skipped;             ///< which skip rule applied, empty when none
    uint32_t casters_drawn = 0;      ///< caster copies (instances) the sun pass draws
    uint32_t casters_culled = 0;     ///< casting copies outside the light volume
    uint64_t triangles_drawn = 0;    ///< triangles of the copies drawn
    LightSpace ls;
    KernelMethod method = KernelMethod::Auto; ///< the method that ran (auto resolved)
    std::string method_reason;                ///< why auto chose it, plus the rank or slab count
    OffGroundKernel off_ground;               ///< how receivers off the ground are evaluated
    LevelTexels texels;                       ///< a view level's: rendered, filtered or kept this frame
    graph::ImageHandle sun_map;               ///< RGBA32F (sums, T)
    graph::ImageHandle nearest;               ///< RG32F nearest and farthest caster depth
    graph::ImageHandle visibility;            ///< R32F V in light space
    /// R32UI tile classes of sat and brute frames with skip_unneeded; invalid otherwise.
    graph::ImageHandle tiles;
    /// A view level's marks of the tiles its pixels read: the kernels write V there only.
    /// Invalid: V is written everywhere (the ground map, a level kept for later frames).
    graph::ImageHandle view_tiles;
    /// Height slabs (off_ground.height_slabs, or layered with 2+ slabs): each slab's map (the
    /// sun map's format) and their plan. Off-ground receivers read them: each slab above the
    /// receiver's height gets its own distance. Empty otherwise.
    std::vector<graph::ImageHandle> slab_maps;
    SlabPlan slab_plan;
};

/// A per-pixel frame: the cascade levels' passes and the screen-space mask.
struct ViewFrame {
    SunState sun;
    std::vector<CascadeLevel> plan;   ///< what each level was fitted to
    std::vector<DappledFrame> levels; ///< each level's passes (finest first)
    uint32_t levels_reused = 0;       ///< levels whose kept images stood in for their passes
    graph::ImageHandle mask;          ///< R16_UNORM (kViewMaskFormat), V per pixel before n.L
    /// RGBA32F, with write_positions: world x, y, z, and w = 0 for the sky or, on a surface,
    /// 1 + the level that serves it plus the share the next level takes (2.25: level 1 with a
    /// quarter from level 2; levels.size(): the far field alone).
    graph::ImageHandle positions;
    /// For a forward shader's komorebi_cascades.glsl: its storage buffer's contents (one per
    /// level of `levels`, whose visibility, sun_map and nearest images it samples) and tan_alpha.
    std::vector<CascadeLevelGpu> shader_levels;
    /// Past the last level: the far field (FarFieldPlan), the canopy's mean transmittance
    /// for ground receivers; far.visibility is its R32F map (bilinear, clamped to edge).
    /// Inactive where no caster's shadow falls past the last level: V = 1 there.
    DappledFrame far;
    /// far's entry of the storage buffer, after the levels' (uniform_visibility 1 when inactive).
    CascadeLevelGpu far_level{};
    float tan_alpha = 0.0f;
    /// What komorebi_cascades.glsl's storage buffer holds: shader_levels, then far_level.
    std::vector<CascadeLevelGpu> levels_buffer() const {
        std::vector<CascadeLevelGpu> out = shader_levels;
        out.push_back(far_level);
        return out;
    }
};

} // namespace kmr
