// hard: V = T, the hard shadow, no convolution. Exact enough when every kernel is under
// half a texel, which is when the skip rules run it in place of the chosen method
// (shaders/methods/sun_kernel_hard.comp).
#include "method.hpp"

namespace kmr {

namespace {

using graph::ImageHandle;
using vk::Slot;

class Hard final : public SunKernelMethod {
  public:
    explicit Hard(const MethodSetup& s)
        : kernel_(s.ctx, "sun_kernel_hard.comp", {{"sun_map", Slot::StorageImage}, {"visibility", Slot::StorageImage}},
                  0) {}

    KernelOutputs add(KernelFrame& k) override {
        struct Data {
            ImageHandle map, visibility;
        };
        return {k.graph
                    .add_pass<Data>(
                        "kernel.hard", graph::PassKind::Compute,
                        [&](graph::PassBuilder& b, Data& d) {
                            d.map = b.read_storage(k.frame.sun_map);
                            d.visibility = b.write_storage(k.create_visibility(b));
                        },
                        [this, ls = k.ls()](const Data& d, graph::PassContext& c) {
                            kernel_.dispatch(
                                c.cmd(), {vk::storage_image(c.view(d.map)), vk::storage_image(c.view(d.visibility))},
                                kernel_groups(ls));
                        })
                    .visibility};
    }

  private:
    vk::ComputeKernel kernel_;
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Hard>(const MethodSetup& setup) {
    return std::make_unique<Hard>(setup);
}

} // namespace kmr
