// The method table, expanded from KMR_KERNEL_METHODS: names, summaries, factories.
#include "komorebi/base/error.hpp"
#include "method.hpp"

#include <iterator>

namespace kmr {

namespace {

using Factory = std::unique_ptr<SunKernelMethod> (*)(const MethodSetup&);

#define KMR_KERNEL_METHOD_INFO(id, name, summary) {KernelMethod::id, name, summary},
constexpr KernelMethodInfo kMethods[] = {KMR_KERNEL_METHODS(KMR_KERNEL_METHOD_INFO)};
#undef KMR_KERNEL_METHOD_INFO

#define KMR_KERNEL_METHOD_MAKE(id, name, summary) &make_kernel_method<KernelMethod::id>,
constexpr Factory kFactories[] = {KMR_KERNEL_METHODS(KMR_KERNEL_METHOD_MAKE)};
#undef KMR_KERNEL_METHOD_MAKE

constexpr int kCount = int(std::size(kMethods));
static_assert(int(KernelMethod::Auto) == kCount, "Auto follows the registered methods");

} // namespace

std::span<const KernelMethodInfo> kernel_methods() {
    return kMethods;
}

const char* kernel_method_name(KernelMethod method) {
    const int i = int(method);
    return i >= 0 && i < kCount ? kMethods[i].name : "auto";
}

std::string kernel_method_choices() {
    std::string names = "auto";
    for (const KernelMethodInfo& m : kMethods)
        names += std::string("|") + m.name;
    return names;
}

KernelMethod parse_kernel_method(const std::string& name) {
    if (name == "auto") return KernelMethod::Auto;
    std::string names = "auto";
    for (const KernelMethodInfo& m : kMethods) {
        if (name == m.name) return m.method;
        names += std::string(", ") + m.name;
    }
    throw InputError("--method: '" + name + "' is not a kernel method (" + names + ")");
}

std::unique_ptr<SunKernelMethod> create_kernel_method(KernelMethod method, const MethodSetup& setup) {
    const int i = int(method);
    if (i < 0 || i >= kCount) throw RuntimeError("create_kernel_method: 'auto' must be resolved first");
    return kFactories[i](setup);
}

} // namespace kmr
