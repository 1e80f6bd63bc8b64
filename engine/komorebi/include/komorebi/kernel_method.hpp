#pragma once
// The sun-kernel methods: how V(x) = sum S(delta) T(x + t delta) / sum S is computed
// from the sun map. Each method is one unit, engine/komorebi/src/methods/<name>.cpp (its
// passes and their recording) with its shader(s) in shaders/, registered by one line of
// KMR_KERNEL_METHODS below; the CLI's accepted values and help, the walkthrough's list,
// the benchmark's sweep and the README's method table are all read from this list.
// `auto` is not a method: kmr::choose_method (choose_method.hpp) picks one per frame.

#include <span>
#include <string>

namespace kmr {

// X(Enumerator, "name", "what it does, one line (the README's method table)")
#define KMR_KERNEL_METHODS(X)                                                                                          \
    X(Brute, "brute", "gathers the rasterized shape at each receiver's radius, O(r^2): the yardstick")                 \
    X(Sat, "sat", "row spans over row prefix sums, 33 SAT strips beyond r = 16: exact for disks, O(1) in r")           \
    X(Separable, "separable", "rank-k SVD of the shape in two 1D passes, O(k r); low ranks ring negative")             \
    X(Layered, "layered", "K height slabs, each by sat at its own t; joint integral where 2+ slabs overlap")           \
    X(Pcss, "pcss", "baseline: PCSS, Poisson-disk blocker search and PCF over the nearest-caster depth")               \
    X(Hard, "hard", "V = T, no convolution: exact when every kernel is under half a texel")                            \
    /* a new method: one line above this one */

/// A sun-kernel method, or Auto (chosen per frame by kmr::choose_method).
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

} // namespace kmr
