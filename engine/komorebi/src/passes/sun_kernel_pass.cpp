#include "passes/sun_kernel_pass.hpp"

#include "kernel_push.h"
#include "komorebi/base/error.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/sun/spans.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/transfer.hpp"

#include <algorithm>
#include <cmath>

namespace kmr {

using graph::BufferHandle;
using graph::ImageHandle;
using graph::PassBuilder;
using graph::PassContext;
using graph::PassKind;
using vk::Slot;

namespace {

constexpr uint32_t kGroup2d = 8;
constexpr uint32_t kGroup1d = 64;

} // namespace

SunKernelPass::SunKernelPass(const vk::Context& ctx, const sun::Shape& shape)
    : ctx_(ctx), shape_(shape), tan_alpha_(std::tan(shape.desc().radius_deg * M_PI / 180.0)) {
    row_sums_ = vk::ComputeKernel(
        ctx, "sat_rows.comp",
        {{"sun_map", Slot::StorageImage}, {"row_sums", Slot::StorageImage}, {"row_t", Slot::StorageBuffer}},
        sizeof(gpu::RowSumsPush));
    columns_ = vk::ComputeKernel(
        ctx, "sat_columns.comp",
        {{"row_sums", Slot::StorageImage}, {"sat", Slot::StorageImage}, {"sat_t", Slot::StorageBuffer}}, 0);
    tiles_ = vk::ComputeKernel(
        ctx, "sun_kernel_tiles.comp",
        {{"sat", Slot::StorageImage}, {"tiles", Slot::StorageImage}, {"view_tiles", Slot::StorageImage}},
        sizeof(gpu::ReceiverKernelPush));
    spans_kernel_ = vk::ComputeKernel(ctx, "sun_kernel_sat.comp",
                                      {{"sat", Slot::StorageImage},
                                       {"row_t", Slot::StorageBuffer},
                                       {"span_offsets", Slot::StorageBuffer},
                                       {"spans", Slot::StorageBuffer},
                                       {"span_weights", Slot::StorageBuffer},
                                       {"visibility", Slot::StorageImage},
                                       {"tiles", Slot::StorageImage},
                                       {"sat_t", Slot::StorageBuffer}},
                                      sizeof(gpu::ReceiverKernelPush));
    // Never read (the push constant turns the early-out off), but a bound binding must be valid.
    no_tiles_ = vk::Image(
        ctx, {1, 1, kTileFormat, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1, "sun.no_tiles"});
    const uint32_t mixed = kTileMixed;
    vk::upload_image(
        ctx, no_tiles_, &mixed,
        {VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT});
}

void SunKernelPass::prepare(const LightSpace& ls, vk::DeferredUploads& uploads) {
    const int wanted = std::clamp(static_cast<int>(std::ceil(ls.max_kernel_radius_texels)) + 1, 1, kMaxRadius);
    if (wanted <= table_radius_) return;
    // Frames in flight may still read the old tables: they live until those have finished.
    for (vk::Buffer* old : {&span_offsets_, &spans_, &span_weights_})
        if (old->handle()) uploads.retire(std::make_shared<vk::Buffer>(std::move(*old)));
    sun::SpanTable table = sun::build_span_table(shape_, wanted);
    auto make = [&](const void* data, size_t bytes, const char* name) {
        vk::Buffer b(ctx_, {std::max<size_t>(bytes, 16),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, name});
        uploads.buffer(b, data, bytes);
        return b;
    };
    span_offsets_ = make(table.offsets.data(), table.offsets.size() * sizeof(int32_t), "sun.span_offsets");
    spans_ = make(table.spans.data(), table.spans.size() * sizeof(int32_t), "sun.spans");
    span_weights_ = make(table.weights.data(), table.weights.size() * sizeof(float), "sun.span_weights");
    table_radius_ = wanted;
}

VkExtent2D SunKernelPass::tile_grid(const LightSpace& ls) {
    return {(ls.width + kTile - 1) / kTile, (ls.height + kTile - 1) / kTile};
}

void SunKernelPass::record_row_sums(VkCommandBuffer cmd, const LightSpace& ls, VkImageView sun_map,
                                    VkImageView row_sums, VkBuffer row_t, VkDeviceSize offset) const {
    row_sums_.dispatch(
        cmd,
        {vk::storage_image(sun_map), vk::storage_image(row_sums), vk::storage_buffer(row_t, offset, row_t_bytes(ls))},
        gpu::RowSumsPush{pack(ls)}, vk::groups_1d(ls.height, kGroup1d));
}

void SunKernelPass::record_columns(VkCommandBuffer cmd, const LightSpace& ls, VkImageView row_sums, VkImageView sat,
                                   VkBuffer sat_t, VkDeviceSize offset) const {
    columns_.dispatch(
        cmd, {vk::storage_image(row_sums), vk::storage_image(sat), vk::storage_buffer(sat_t, offset, row_t_bytes(ls))},
        vk::groups_1d(ls.width, kGroup1d));
}

SatBuild SunKernelPass::add_sat_build(graph::RenderGraph& graph, const LightSpace& ls, ImageHandle sun_map,
                                      const std::string& rows_pass, const std::string& columns_pass,
                                      const std::string& resource, const std::string& tag,
                                      const SharedTables* shared) const {
    const VkDeviceSize offset = shared ? shared->offset : 0;
    const uint32_t w = ls.width, h = ls.height;
    struct SumsData {
        ImageHandle in, out;
        BufferHandle t;
    }; // t: T alone, packed
    const SumsData& rows = graph.add_pass<SumsData>(
        rows_pass, PassKind::Compute,
        [&](PassBuilder& b, SumsData& d) {
            d.in = b.read_storage(sun_map);
            d.out = b.write_storage(b.create_image(resource + "_rows" + tag, {w, h, kSatFormat}));
            d.t =
                b.write_storage(shared ? shared->row_t : b.create_buffer(resource + "_row_t" + tag, {row_t_bytes(ls)}));
        },
        [this, ls, offset](const SumsData& d, PassContext& c) {
            record_row_sums(c.cmd(), ls, c.view(d.in), c.view(d.out), c.buffer(d.t), offset);
        });
    const SumsData& table = graph.add_pass<SumsData>(
        columns_pass, PassKind::Compute,
        [&](PassBuilder& b, SumsData& d) {
            d.in = b.read_storage(rows.out);
            // Transposed: height x width (sat_layout.glsl).
            d.out = b.write_storage(b.create_image(resource + tag, {h, w, kSatFormat}));
            d.t = b.write_storage(shared ? shared->sat_t : b.create_buffer(resource + "_t" + tag, {row_t_bytes(ls)}));
        },
        [this, ls, offset](const SumsData& d, PassContext& c) {
            record_columns(c.cmd(), ls, c.view(d.in), c.view(d.out), c.buffer(d.t), offset);
        });
    return {rows.out, table.out, rows.t, table.t};
}

ImageHandle SunKernelPass::add_tiles(graph::RenderGraph& graph, const LightSpace& ls, ImageHandle sat,
                                     ImageHandle view_tiles) const {
    struct TilesData {
        ImageHandle sat, view_tiles, tiles;
    };
    const VkExtent2D grid = tile_grid(ls);
    return graph
        .add_pass<TilesData>(
            "kernel.tiles", PassKind::Compute,
            [&](PassBuilder& b, TilesData& d) {
                d.sat = b.read_storage(sat);
                if (view_tiles.valid()) d.view_tiles = b.read_storage(view_tiles);
                d.tiles = b.write_storage(b.create_image("tiles", {grid.width, grid.height, kTileFormat}));
            },
            [this, ls](const TilesData& d, PassContext& c) {
                const bool view = d.view_tiles.valid();
                const gpu::ReceiverKernelPush push{pack(ls), tan_alpha(), max_radius(), std::max(table_radius_, 1),
                                                   0,        view ? 1 : 0};
                const VkExtent2D g = tile_grid(ls);
                tiles_.dispatch(c.cmd(),
                                {vk::storage_image(c.view(d.sat)), vk::storage_image(c.view(d.tiles)),
                                 vk::storage_image(tiles_or_none(view ? c.view(d.view_tiles) : VK_NULL_HANDLE))},
                                push, vk::groups_2d(g.width, g.height, kGroup2d));
            })
        .tiles;
}

graph::ImageHandle SunKernelPass::add_spans(graph::RenderGraph& graph, const std::string& name, const LightSpace& ls,
                                            const SatBuild& sat, graph::ImageHandle tiles,
                                            const std::string& target) const {
    struct Data {
        graph::ImageHandle sat, tiles, visibility;
        graph::BufferHandle row_t, sat_t;
    };
    return graph
        .add_pass<Data>(
            name, graph::PassKind::Compute,
            [&](graph::PassBuilder& b, Data& d) {
                d.sat = b.read_storage(sat.sat);
                d.row_t = b.read_storage(sat.row_t);
                d.sat_t = b.read_storage(sat.sat_t);
                if (tiles.valid()) d.tiles = b.read_storage(tiles);
                d.visibility = b.write_storage(b.create_image(target, {ls.width, ls.height, kVisibilityFormat}));
            },
            [this, ls](const Data& d, graph::PassContext& c) {
                const VkImageView t = d.tiles.valid() ? c.view(d.tiles) : VK_NULL_HANDLE;
                record_spans(c.cmd(), ls, {c.view(d.sat), c.buffer(d.row_t), c.buffer(d.sat_t), t},
                             c.view(d.visibility));
            })
        .visibility;
}

void SunKernelPass::record_spans(VkCommandBuffer cmd, const LightSpace& ls, const SpanInputs& in,
                                 VkImageView visibility) const {
    if (table_radius_ < 1) throw RuntimeError("SunKernelPass::record_spans before prepare()");
    const gpu::ReceiverKernelPush push{pack(ls), tan_alpha(), max_radius(), table_radius_, in.tiles ? 1 : 0};
    spans_kernel_.dispatch(cmd,
                           {vk::storage_image(in.sat), vk::storage_buffer(in.row_t), span_tables()[0], span_tables()[1],
                            span_tables()[2], vk::storage_image(visibility), vk::storage_image(tiles_or_none(in.tiles)),
                            vk::storage_buffer(in.sat_t)},
                           push, vk::groups_2d(ls.width, ls.height, kGroup2d));
}

} // namespace kmr
