#pragma once
// What a host sets: the sun-kernel methods and their options, the wind, the view's
// cascades and DappledSettings, everything that decides one frame's dappled light.

#include "komorebi/gpu_types.hpp"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>

namespace kmr {

// ---- The sun-kernel methods ---------------------------------------------------------------
// How V(x) = sum S(delta) T(x + t delta) / sum S is computed from the sun map. Each method is
// one unit, engine/komorebi/src/methods/<name>.cpp with its shader(s) in shaders/methods/,
// registered by one line of KMR_KERNEL_METHODS below; the CLI's accepted values and help, the
// walkthrough's list, the benchmark's sweep and the README's method table all read this list.
// `auto` is not a method: the frame plan picks one per level.

// X(Enumerator, "name", "what it does, one line (the README's method table)")
#define KMR_KERNEL_METHODS(X)                                                                                          \
    X(Brute, "brute", "gathers the rasterized shape at each receiver's radius, O(r^2): the yardstick")                 \
    X(Sat, "sat", "row spans over row prefix sums, 33 SAT strips beyond r = 16: exact for disks, O(1) in r")           \
    X(Separable, "separable", "rank-k SVD of the shape in two 1D passes, O(k r); low ranks ring negative")             \
    X(Layered, "layered", "K height slabs, each by sat at its own t; joint integral where 2+ slabs overlap")           \
    X(Pcss, "pcss", "baseline: PCSS, Poisson-disk blocker search and PCF over the nearest-caster depth")               \
    X(Hard, "hard", "V = T, no convolution: exact when every kernel is under half a texel")                            \
    /* a new method: one line above this one */

/// A sun-kernel method, or Auto (chosen per frame and level by the frame plan).
enum class KernelMethod {
#define KMR_KERNEL_METHOD_ENUM(id, name, summary) id,
    KMR_KERNEL_METHODS(KMR_KERNEL_METHOD_ENUM)
#undef KMR_KERNEL_METHOD_ENUM
        Auto,
};

/// One registered method.
struct KernelMethodInfo {
    KernelMethod method;
    const char* name;    ///< what --method accepts
    const char* summary; ///< one line, for help texts and the README
};

/// Every registered method, in KMR_KERNEL_METHODS order (Auto is not among them).
std::span<const KernelMethodInfo> kernel_methods();
/// A method's name ("auto" for Auto).
const char* kernel_method_name(KernelMethod method);
/// The method named `name` ("auto" included); throws kmr::InputError listing the names.
KernelMethod parse_kernel_method(const std::string& name);
/// "auto|brute|sat|..." for help texts.
std::string kernel_method_choices();

/// separable: how it picks its rank.
struct SeparableOptions {
    static constexpr int kMaxRank = 8; ///< two RGBA32F intermediates
    int rank = 0;                      ///< 1..kMaxRank, or 0: the smallest rank within error_budget
    /// Relative Frobenius error of the 64^2 rasterized kernel, for rank 0. 0.15 gives the
    /// disk rank 4: against brute the error stops falling there (separable_test.cpp).
    double error_budget = 0.15;
    bool operator==(const SeparableOptions&) const = default;
};

/// layered: where two or more slabs are partial over a receiver's kernel, V is their
/// joint integral over the sun's shape rather than the product of the slabs' V_k.
struct JointOptions {
    bool enabled = true;         ///< false: V = prod V_k everywhere (kernel.layered_combine)
    double error_budget = 0.004; ///< RMS quadrature error wanted at a receiver on an edge
    int samples_per_axis = 0;    ///< n of the n x n grid over the sun's square; 0: from the budget
    bool operator==(const JointOptions&) const = default;
};

/// pcss (the baseline): tap counts.
struct PcssOptions {
    static constexpr int kMaxTaps = 64;
    int blocker_taps = 16; ///< blocker-search taps, [1, kMaxTaps]
    int pcf_taps = 32;     ///< filtering taps, [1, kMaxTaps]
    bool operator==(const PcssOptions&) const = default;
};

// ---- Wind ---------------------------------------------------------------------------------
// The time the shaders see is wrapped here, in double, to [0, kWindPeriod): the motion is
// continuous across the wrap, and fp32 time never loses precision however long a program runs.

/// What a user sets.
struct WindSettings {
    double strength = 1.0; ///< 0 = still (bit-for-bit constant frames); 1 = a fresh breeze, twig tips lean ~0.2 m
    double direction_deg = 270.0; ///< where the wind comes from, clockwise from north (270: a west wind, blowing east)
    double gust_frequency_hz = 0.05; ///< gusts per second, rounded to whole cycles per kWindPeriod (at least one)
    double flutter = 1.0;            ///< leaf flutter amount, 0 = leaves ride rigidly on their twigs
};

/// `seconds` wrapped to [0, kWindPeriod) in double (negative times wrap too).
double wrap_wind_time(double seconds);
/// The shader parameters for `settings` at simulation time `seconds`. Throws
/// kmr::InputError naming the field when a value is negative or not finite.
WindGpu make_wind_gpu(const WindSettings& settings, double seconds);
/// Unit vector (x, z) the wind blows toward for `direction_deg` (where it comes from).
glm::dvec2 wind_heading(double direction_deg);

// ---- Where the light is wanted ----------------------------------------------------------

/// A rectangle on the ground plane y = 0 (metres, x0 < x1, z0 < z1; z0 is the north edge).
struct GroundRect {
    double x0 = -5, z0 = -5, x1 = 5, z1 = 5;
    double width() const { return x1 - x0; }
    double depth() const { return z1 - z0; }
    bool operator==(const GroundRect&) const = default;
};

/// Camera-centred cascades of the sun map: N nested levels, each fitted to what the camera
/// sees within its distance, with a texel from the pixel footprint it serves
/// (docs/design.md#per-pixel-visibility).
struct CascadeOptions {
    static constexpr int kMaxLevels = kmr::kMaxLevels;
    /// The widest kernel a level's map may hold, in its texels: a level whose pixel
    /// footprint would give wider kernels (a low sun) gets a coarser texel instead. At 24
    /// the narrowest sun images keep a radius of ~8 texels, enough for a crescent, and a
    /// 15 degree sun's maps shrink ~8x.
    static constexpr double kMaxKernelTexels = 24.0;
    /// Texels over which a level fades into the next coarser one (view_visibility), in a
    /// band each level's map adds around its receivers, so the level holds all of them at
    /// full weight.
    static constexpr uint32_t kBlendTexels = 16;
    /// The most frames a level may lag the wind by (CascadeOptions::wind_refresh).
    static constexpr uint32_t kMaxWindRefresh = 60;
    /// 4 levels: at eye level (1.6 m) with a 50 degree field of view, level 0 (6 m) holds the
    /// ground where sun images span several pixels; each further level doubles to triples
    /// the distance at half the pixel footprint, and the last reaches max_distance.
    int levels = 4;
    double first_distance = 6.0; ///< metres from the eye that level 0 covers
    double max_distance = 100.0; ///< metres the last level covers; the far field beyond it
    /// Metres from the eye the far field reaches: ground past the last level takes the
    /// canopy's mean transmittance along the sun ray (one coarse map of the crowns at their
    /// coarsest detail, kept until the sun, the casters or the camera's neighbourhood
    /// change) instead of open sky. 0 (or no further than max_distance): V = 1 past the last level.
    double far_field_distance = 400.0;
    /// The level cache: keep each level's images for later frames, which take them instead
    /// of computing the level again while its window, the sun and the settings stay and the
    /// wind moves its casters by less than cache_motion_texels of its texels (a still view
    /// reruns only the per-pixel pass). A
    /// kept level computes V over its whole map (a later view may read any of it); a level
    /// not kept computes only the tiles this view reads. Off for hosts whose frames never repeat.
    bool level_cache = true;
    /// With the level cache and wind: a kept level stands in for its passes while the wind
    /// has moved its casters (a bound from the wind model, plan/wind_motion.hpp) by at most
    /// this many of its texels since it was computed. 0 (the default): only while they did not
    /// move at all (still wind, or the wind's time held). Measured on a walk through the
    /// 150 m forest with every level in sight (tests/komorebi/level_cache_test.cpp prints
    /// each value): 0.25 takes the coarsest levels every other frame and puts the view's V
    /// 0.0069 RMSE from a fresh frame's in the worst frame, 0.5 0.0097, 1 0.0128: one frame
    /// of the leaves' flutter shows on every level, beyond the 0.002 a cached frame may differ.
    double cache_motion_texels = 0.0;
    /// With the level cache and wind, how often each level follows the wind: level k is
    /// computed anew every wind_refresh[k] frames and stands in for its passes on the frames
    /// between (its casters lag the wind by up to wind_refresh[k] - 1 frames), the levels'
    /// refreshes staggered so that they do not fall on one frame. 1: every frame. Its window,
    /// the sun and the settings must still hold, as for any kept level.
    /// The default: levels 0 and 1 (to 15 m, where sun images are centimetres) every frame,
    /// levels 2 and 3 every second frame on alternate frames. Measured on a walk through the
    /// 150 m forest against the truth at each frame's own wind time
    /// (tests/komorebi/level_cache_test.cpp prints each policy): no distance band's RMSE
    /// rises (fresh 0.0060 / 0.0435 / 0.0000 / 0.0655 at 2-6 / 6-15 / 15-40 / 40-100 m,
    /// this 0.0060 / 0.0435 / 0.0000 / 0.0636); level 1 too would add 0.0007 at 6-15 m. The
    /// walk's frame is 0.87x (the glade) and 0.79x (10 000 card oaks) what it was when every
    /// level followed the wind each frame, for about twice the transient memory: a frame that
    /// computes a far level and one that takes it are two graph shapes, each with its
    /// transients (BENCHMARKS.md, "Walking with wind").
    std::array<uint32_t, kMaxLevels> wind_refresh{1, 1, 2, 2};
    /// The levels from this one on draw their casters at rest whatever the wind, and are kept
    /// as still levels are (kMaxLevels: every level follows the wind).
    int still_casters_from = kMaxLevels;
    /// A level not kept computes V only on the tiles whose texels the view's ground pixels
    /// read: the mask is the same. Turn it off when a forward shader reads the cascades
    /// (komorebi_cascades.glsl) at ground positions the depth buffer handed to the module
    /// does not show (another camera, ground drawn after that depth).
    bool skip_unseen_tiles = true;
    bool operator==(const CascadeOptions&) const = default;
};

/// Everything that decides one frame's dappled light.
struct DappledSettings {
    double sun_elevation_deg = 60.0;
    double sun_azimuth_deg = 180.0;
    KernelMethod method = KernelMethod::Auto;
    SeparableOptions separable; ///< rank (0: from the error budget) for separable
    int layers = 4;             ///< height slabs for layered, [1, kMaxSlabs]
    JointOptions joint;         ///< layered: the joint integral where 2+ slabs are partial
    PcssOptions pcss;           ///< tap counts of the pcss baseline
    GroundRect receivers;       ///< ground region whose visibility matters (not a view's: it fits its own)
    double ground_texel = 0.01; ///< metres per ground sample wanted
    uint32_t sun_map_size = 0;  ///< 0: chosen from ground_texel, the sun and its images
    uint32_t max_sun_map_size = 4096;
    WindGpu wind; ///< make_wind_gpu(); strength 0 = still
    /// Apply the skip rules (except the sun-down one, which always applies) and the reuse of
    /// an unchanged frame. Off only to measure what they save and that they change nothing.
    bool skip_unneeded = true;
    /// Draw crowns of alpha-tested cards thinned where a sun map's texel is coarser than
    /// their cards (one card in 4^L, grown to hide the sky the crown hides; a view's finest
    /// level always draws every card). Off by default: on a clumped crown the mean shade
    /// holds (-0.0025) but 4x4-texel footprints move by 0.065 RMS (tests/komorebi/
    /// card_lod_test.cpp), beyond the 0.01 a level may change.
    bool thin_card_crowns = false;
    bool operator==(const DappledSettings&) const = default;
};

/// True when `a` and `b` give bit-identical visibility for the same casters: equal, except
/// that two still winds are equal whatever their time and direction (WindGpu::still).
bool same_visibility_inputs(const DappledSettings& a, const DappledSettings& b);

} // namespace kmr
