// sat: the shape's row spans over the sun map's row prefix sums (2 taps a span), kernels
// wider than 16 texels as 33 SAT strips, uniform footprints by one SAT box: exact for
// binary shapes at O(1) in the radius. The span kernel itself is SunKernelPass's, since
// layered runs it too, slab by slab (shaders/sun_kernel_sat.comp).
#include "method.hpp"

namespace kmr {

namespace {

using graph::BufferHandle;
using graph::ImageHandle;

class Sat final : public SunKernelMethod {
  public:
    explicit Sat(const MethodSetup& s) : core_(s.core) {}

    ImageHandle add(KernelFrame& k) override {
        const SatBuild& sat = k.sun_sat();
        if (k.settings.skip_unneeded) k.frame.tiles = core_.add_tiles(k.graph, k.ls(), sat.sat, k.frame.view_tiles);
        struct Data {
            ImageHandle sat, tiles, visibility;
            BufferHandle row_t, sat_t;
        };
        return k.graph
            .add_pass<Data>(
                "kernel.sat", graph::PassKind::Compute,
                [&](graph::PassBuilder& b, Data& d) {
                    d.sat = b.read_storage(sat.sat);
                    d.row_t = b.read_storage(sat.row_t);
                    d.sat_t = b.read_storage(sat.sat_t);
                    if (k.frame.tiles.valid()) d.tiles = b.read_storage(k.frame.tiles);
                    d.visibility = b.write_storage(k.create_visibility(b));
                },
                [this, ls = k.ls()](const Data& d, graph::PassContext& c) {
                    const VkImageView tiles = d.tiles.valid() ? c.view(d.tiles) : VK_NULL_HANDLE;
                    core_.record_spans(c.cmd(), ls, {c.view(d.sat), c.buffer(d.row_t), c.buffer(d.sat_t), tiles},
                                       c.view(d.visibility));
                })
            .visibility;
    }

  private:
    const SunKernelPass& core_;
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Sat>(const MethodSetup& setup) {
    return std::make_unique<Sat>(setup);
}

} // namespace kmr
