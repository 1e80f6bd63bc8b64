// layered: for canopies whose leaves lie at many depths. The casters are split into K
// height slabs, each slab gets its own sun map, SAT and span kernel at its own distance
// t_k (the opacity-weighted mean depth of the slab's casters over the receiver's
// footprint), and V = prod_k V_k:
//
//   sun.layers               casters                -> K slab maps (the sun map's format)
//   kernel.layered_rows.k    slab map k             -> row prefix sums       } SunKernelPass,
//   kernel.layered_columns.k row sums               -> SAT                   } as the sat method
//   kernel.layered_lists     -                      -> the work lists' heads set to no work
//   kernel.layered_pack      slab maps              -> every slab's T in one texel (16-bit)
//   kernel.layered_classify  SATs, T SATs           -> V where no slab is partial (each
//                                                      slab's t_k and box test); the other
//                                                      texels listed by how many are
//   kernel.layered_partial   list, T row sums, SAT  -> V: one partial slab's span kernel
//   kernel.layered_joint     list, packed T         -> V: the joint integral of 2+ slabs
//   (the joint passes' T row sums and T SATs: every slab's in one buffer each)
//   or, without the joint (JointOptions::enabled = false):
//   kernel.tiles, kernel.layered_spans.k  SAT + row sums -> V_k (the sat method's kernel)
//   kernel.layered_combine   V_0 .. V_{K-1}         -> V = prod V_k
//
// Cost: one raster of the casters into K targets, K SAT builds (memory: K slab maps, row
// sums and SATs of 16 bytes a texel each), then one kernel pass.
// The product prod V_k assumes the slabs' transmittances are independent over the sun's
// footprint: exact where at most one slab is partial over a receiver's kernel, wrong
// where gaps in two slabs line up (too dark) or are offset (too bright). The joint
// combine (JointOptions, on by default) keeps the product there and integrates
// int S(d) prod_k T_k(x + t_k d) dd directly, by quadrature over the sun's shape, where two
// or more slabs are partial. K = 1 is the single-layer sat method, bit for bit.
// Slabs are uniform in height over the casters' height range: for a ground receiver
// t = h / sin e, so equal heights share a kernel radius, and a horizontal layer is never
// split across slabs at an oblique sun (a split along L leaks light at the seam).
// Shaders: sun_map.vert + sun_layers.frag, sun_kernel_sat.comp, sun_kernel_layered_combine.comp,
// sun_kernel_layered_classify.comp, _partial.comp and _joint.comp (common/layered_slabs.glsl:
// why three passes).
#include "komorebi/base/error.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"
#include "method.hpp"
#include "passes/slab_raster_pass.hpp"
#include "passes/work_list.hpp"
#include "plan/slabs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace kmr {

namespace {

using graph::BufferHandle;
using graph::ImageHandle;
using vk::Slot;

/// Resolution of the shape table the joint quadrature weights its points with.
constexpr int kShapeCells = 128;

using Slabs = SlabMaps;

/// Binding lists of the combine (slab V_k, then V) and the joint passes, all three the same
/// (slab SATs, the shape table, V, the span tables, the view's tile marks, every slab's T row
/// sums and T SAT, the two work lists and their dispatches, every slab's T packed:
/// common/layered_slabs.glsl).
/// Slabs past the plan's count repeat slab 0 and are not read.
std::vector<vk::Binding> combine_bindings() {
    std::vector<vk::Binding> b(kMaxSlabs, {"slab_visibility", Slot::StorageImage});
    b.push_back({"visibility", Slot::StorageImage});
    return b;
}

std::vector<vk::Binding> joint_bindings() {
    std::vector<vk::Binding> b(kMaxSlabs, {"slab_sat", Slot::StorageImage});
    b.push_back({"shape_cells", Slot::StorageBuffer});
    b.push_back({"visibility", Slot::StorageImage});
    for (const char* name : {"span_offsets", "spans", "span_weights"})
        b.push_back({name, Slot::StorageBuffer});
    b.push_back({"view_tiles", Slot::StorageImage});
    for (const char* name : {"slab_row_t", "slab_sat_t", "lists"})
        b.push_back({name, Slot::StorageBuffer});
    b.push_back({"slab_t_packed", Slot::StorageImage});
    return b;
}

/// Binding list of kernel.layered_pack: the slab maps, then the packed T.
std::vector<vk::Binding> pack_bindings() {
    std::vector<vk::Binding> b(kMaxSlabs, {"slab_map", Slot::StorageImage});
    b.push_back({"packed_t", Slot::StorageImage});
    return b;
}

/// Bytes of one list record (a uvec4) and the offsets of the two lists' heads in their buffer
/// (common/layered_slabs.glsl).
constexpr VkDeviceSize kRecordBytes = 16, kPartialArgs = 0, kJointArgs = kWorkListHeadBytes;

class Layered final : public SunKernelMethod {
  public:
    explicit Layered(const MethodSetup& s)
        : ctx_(s.ctx), scene_(s.scene), core_(s.core), raster_(s.ctx, s.scene),
          combine_(s.ctx, "sun_kernel_layered_combine.comp", combine_bindings(), sizeof(gpu::CombinePush)),
          pack_(s.ctx, "sun_kernel_layered_pack.comp", pack_bindings(), 0),
          classify_(s.ctx, "sun_kernel_layered_classify.comp", joint_bindings(), sizeof(gpu::JointPush)),
          partial_(s.ctx, "sun_kernel_layered_partial.comp", joint_bindings(), sizeof(gpu::JointPush)),
          joint_(s.ctx, "sun_kernel_layered_joint.comp", joint_bindings(), sizeof(gpu::JointPush)) {
        // Cell-averaged radiance; the weights' scale does not matter (the shader normalises).
        const sun::KernelImage k = core_.shape().rasterize(kShapeCells, 4);
        const std::vector<float> cells(k.values.begin(), k.values.end());
        const size_t bytes = cells.size() * sizeof(float);
        shape_cells_ = vk::Buffer(s.ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                          false, "sun.layered_shape"});
        s.uploads.buffer(shape_cells_, cells.data(), bytes);
    }

    KernelOutputs add(KernelFrame& k) override {
        const DappledSettings& s = k.settings;
        const SlabPlan plan = plan_slabs(scene_.caster_bounds(), s.layers);
        char text[120];
        std::snprintf(text, sizeof text, "; %d height slabs of %.2f m from %.2f m", plan.count,
                      plan.per_metre > 0 ? 1.0 / plan.per_metre : 0.0, double(plan.lowest));
        KernelOutputs out;
        out.reason = text;

        const LightSpace ls = k.ls();
        const int K = plan.count;
        const Slabs maps = raster_.add(k.graph, ls, s.wind, plan, k.draws);
        if (K > 1) { // off-ground receivers read the slabs (K = 1 is the sun map itself)
            out.slab_maps.assign(maps.begin(), maps.begin() + K);
            out.slab_plan = plan;
        }

        // The joint passes index every slab's T row sums and T SAT in two buffers.
        const bool joint = s.joint.enabled && K > 1;
        const VkDeviceSize stride = SunKernelPass::shared_stride(ls);
        SharedTables shared;
        if (joint) {
            shared.row_t = k.graph.create_buffer("slab_row_t", {stride * VkDeviceSize(K)});
            shared.sat_t = k.graph.create_buffer("slab_sat_t", {stride * VkDeviceSize(K)});
        }
        std::array<SatBuild, kMaxSlabs> builds;
        for (int i = 0; i < K; ++i) {
            const std::string tag = "." + std::to_string(i);
            shared.offset = stride * VkDeviceSize(i);
            builds[i] = core_.add_sat_build(k.graph, ls, maps[i], "kernel.layered_rows" + tag,
                                            "kernel.layered_columns" + tag, "slab_sat", tag, joint ? &shared : nullptr);
            if (joint) shared = {builds[i].row_t, builds[i].sat_t, 0};
        }
        out.visibility =
            joint ? add_joint(k, K, builds, shared, maps, out.reason) : add_combine(k, K, add_slab_spans(k, K, builds));
        return out;
    }

  private:
    /// kernel.layered_spans.k: slab by slab, the sat method exactly as the single-layer frame runs it.
    Slabs add_slab_spans(KernelFrame& k, int K, const std::array<SatBuild, kMaxSlabs>& builds) {
        const LightSpace ls = k.ls();
        Slabs slab_v;
        for (int i = 0; i < K; ++i) {
            const SatBuild& slab = builds[i];
            const std::string tag = "." + std::to_string(i);
            // A slab's uniform tiles: V_k is exactly 0 or 1 there (and unseen ones are skipped).
            const ImageHandle slab_tiles =
                k.settings.skip_unneeded ? core_.add_tiles(k.graph, ls, slab.sat, k.frame.view_tiles) : ImageHandle{};
            slab_v[i] =
                core_.add_spans(k.graph, "kernel.layered_spans" + tag, ls, slab, slab_tiles, "slab_visibility" + tag);
        }
        return slab_v;
    }

    /// kernel.layered_combine: V = product of the K slab visibilities.
    ImageHandle add_combine(KernelFrame& k, int K, const Slabs& slab_v) {
        struct CombineData {
            Slabs slabs;
            ImageHandle visibility;
        };
        return k.graph
            .add_pass<CombineData>(
                "kernel.layered_combine", graph::PassKind::Compute,
                [&](graph::PassBuilder& b, CombineData& d) {
                    for (int i = 0; i < K; ++i)
                        d.slabs[i] = b.read_storage(slab_v[i]);
                    d.visibility = b.write_storage(k.create_visibility(b));
                },
                [this, ls = k.ls(), K](const CombineData& d, graph::PassContext& c) {
                    std::vector<vk::Bound> bound;
                    for (int i = 0; i < kMaxSlabs; ++i)
                        bound.push_back(vk::storage_image(c.view(d.slabs[i < K ? i : 0])));
                    bound.push_back(vk::storage_image(c.view(d.visibility)));
                    combine_.dispatch(c.cmd(), bound, gpu::CombinePush{K, 0, 0, 0}, kernel_groups(ls));
                })
            .visibility;
    }

    /// The joint passes' resources, in their shared binding order (joint_bindings).
    struct JointData {
        Slabs sats;
        ImageHandle packed_t;
        ImageHandle view_tiles, visibility;
        BufferHandle row_t, sat_t, lists;
    };

    /// Declares the reads the three joint passes share: the slab SATs, the packed T and the T
    /// tables (one binding list for all three; each reads part of it).
    static void read_slabs(graph::PassBuilder& b, JointData& d, int K, const std::array<SatBuild, kMaxSlabs>& builds,
                           const SharedTables& tables, ImageHandle packed_t) {
        for (int i = 0; i < K; ++i)
            d.sats[i] = b.read_storage(builds[i].sat);
        d.packed_t = b.read_storage(packed_t);
        d.row_t = b.read_storage(tables.row_t);
        d.sat_t = b.read_storage(tables.sat_t);
    }

    std::vector<vk::Bound> joint_bound(const JointData& d, int K, graph::PassContext& c) const {
        std::vector<vk::Bound> bound;
        for (int i = 0; i < kMaxSlabs; ++i)
            bound.push_back(vk::storage_image(c.view(d.sats[i < K ? i : 0])));
        bound.push_back(vk::storage_buffer(shape_cells_.handle()));
        bound.push_back(vk::storage_image(c.view(d.visibility)));
        for (const vk::Bound& table : core_.span_tables())
            bound.push_back(table);
        bound.push_back(
            vk::storage_image(core_.tiles_or_none(d.view_tiles.valid() ? c.view(d.view_tiles) : VK_NULL_HANDLE)));
        for (BufferHandle b : {d.row_t, d.sat_t, d.lists})
            bound.push_back(vk::storage_buffer(c.buffer(b)));
        bound.push_back(vk::storage_image(c.view(d.packed_t)));
        return bound;
    }

    /// prod V_k where at most one slab is partial, the joint integral elsewhere, in five
    /// passes: kernel.layered_lists empties the lists, kernel.layered_pack packs every slab's
    /// T for the joint integral, kernel.layered_classify writes V where no slab is partial
    /// and lists the other texels, kernel.layered_partial and kernel.layered_joint each run
    /// over their list (dispatched indirectly, by its length).
    ImageHandle add_joint(KernelFrame& k, int K, const std::array<SatBuild, kMaxSlabs>& builds,
                          const SharedTables& tables, const Slabs& maps, std::string& reason) {
        const int n = joint_samples_per_axis(k.settings.joint);
        char text[96];
        std::snprintf(text, sizeof text, "; joint integral (%d x %d points) where 2+ slabs are partial", n, n);
        reason += text;
        const LightSpace ls = k.ls();
        if (ls.width > 0xffff || ls.height > 0xffff) // list records pack x | y << 16
            throw InputError("layered: sun map " + std::to_string(ls.width) + "x" + std::to_string(ls.height) +
                             " is wider than the 65535 texels its work lists can address");
        const int radius = std::max(core_.table_radius(), 1);
        const gpu::JointPush push{pack(ls),
                                  core_.tan_alpha(),
                                  float(radius),
                                  radius,
                                  K,
                                  n,
                                  kShapeCells,
                                  k.frame.view_tiles.valid() ? 1 : 0,
                                  int(SunKernelPass::shared_stride(ls) / sizeof(uint32_t))};

        // Two lists of records (one a texel at most, each list as long as the map) after
        // their two heads.
        const BufferHandle empty =
            add_work_lists(k.graph, "kernel.layered_lists", "layered_lists",
                           2 * kWorkListHeadBytes + 2 * VkDeviceSize(ls.width) * ls.height * kRecordBytes, 2);

        // Every slab's T in one texel for the joint integral (16-bit, as the SATs hold it).
        struct PackData {
            Slabs maps;
            ImageHandle packed_t;
        };
        const ImageHandle packed_t =
            k.graph
                .add_pass<PackData>(
                    "kernel.layered_pack", graph::PassKind::Compute,
                    [&](graph::PassBuilder& b, PackData& d) {
                        for (int i = 0; i < K; ++i)
                            d.maps[i] = b.read_storage(maps[i]);
                        d.packed_t = b.write_storage(
                            b.create_image("slab_t_packed", {ls.width, ls.height, VK_FORMAT_R32G32B32A32_UINT}));
                    },
                    [this, ls, K](const PackData& d, graph::PassContext& c) {
                        auto map = [&](int i) { return vk::storage_image(c.view(d.maps[i < K ? i : 0])); };
                        pack_.dispatch(c.cmd(),
                                       {map(0), map(1), map(2), map(3), map(4), map(5), map(6), map(7),
                                        vk::storage_image(c.view(d.packed_t))},
                                       kernel_groups(ls));
                    })
                .packed_t;

        JointData lists = k.graph.add_pass<JointData>(
            "kernel.layered_classify", graph::PassKind::Compute,
            [&](graph::PassBuilder& b, JointData& d) {
                read_slabs(b, d, K, builds, tables, packed_t);
                if (k.frame.view_tiles.valid()) d.view_tiles = b.read_storage(k.frame.view_tiles);
                d.visibility = b.write_storage(k.create_visibility(b));
                d.lists = b.write_storage(empty);
            },
            [this, push, ls, K](const JointData& d, graph::PassContext& c) {
                classify_.dispatch(c.cmd(), std::span<const vk::Bound>(joint_bound(d, K, c)), push, kernel_groups(ls));
            });

        // The list passes: each reads its list and writes V at the texels listed.
        ImageHandle visibility = lists.visibility;
        for (const bool joint : {false, true}) {
            visibility =
                k.graph
                    .add_pass<JointData>(
                        joint ? "kernel.layered_joint" : "kernel.layered_partial", graph::PassKind::Compute,
                        [&](graph::PassBuilder& b, JointData& d) {
                            read_slabs(b, d, K, builds, tables, packed_t); // unseen tiles: none is listed
                            d.lists = b.read_storage(lists.lists);
                            b.indirect(lists.lists);
                            d.visibility = b.write_storage(visibility);
                        },
                        [this, push, K, joint](const JointData& d, graph::PassContext& c) {
                            const vk::ComputeKernel& kernel = joint ? joint_ : partial_;
                            kernel.dispatch_indirect(c.cmd(), std::span<const vk::Bound>(joint_bound(d, K, c)), push,
                                                     c.buffer(d.lists), joint ? kJointArgs : kPartialArgs);
                        })
                    .visibility;
        }
        return visibility;
    }

    const vk::Context& ctx_;
    const GpuScene& scene_;
    const SunKernelPass& core_;
    SlabRasterPass raster_;
    vk::ComputeKernel combine_, pack_, classify_, partial_, joint_;
    vk::Buffer shape_cells_; ///< the shape over its 2 alpha square, kShapeCells^2 floats
};

} // namespace

template <> std::unique_ptr<SunKernelMethod> make_kernel_method<KernelMethod::Layered>(const MethodSetup& setup) {
    return std::make_unique<Layered>(setup);
}

} // namespace kmr
