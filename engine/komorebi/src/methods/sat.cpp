// sat: the shape's row spans over the sun map's row prefix sums (2 taps a span), kernels
// wider than 16 texels as 33 SAT strips, uniform footprints by one SAT box: exact for
// binary shapes at O(1) in the radius. The span kernel itself is SunKernelPass's, since
// layered runs it too, slab by slab (shaders/methods/sun_kernel_sat.comp).
#include "method.hpp"

namespace kmr {

namespace {

using graph::ImageHandle;

class Sat final : public SunKernelMethod {
  public:
    explicit Sat(const MethodSetup& s) : core_(s.core) {}

    KernelOutputs add(KernelFrame& k) override {
        const SatBuild& sat = k.sun_sat();
        KernelOutputs out;
        if (k.settings.skip_unneeded) out.tiles = core_.add_tiles(k.graph, k.ls(), sat.sat, k.frame.view_tiles);
        out.visibility = core_.add_spans(k.graph, "kernel.sat", k.ls(), sat, out.tiles, "visibility");
        return out;
    }

  private:
    const SunKernelPass& core_;
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Sat>(const MethodSetup& setup) {
    return std::make_unique<Sat>(setup);
}

} // namespace kmr
