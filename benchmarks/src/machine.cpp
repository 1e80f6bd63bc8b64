#include "machine.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

#include <map>
#include <vector>

namespace kmr::bench {

Bandwidth measure_bandwidth(const vk::Context& ctx, uint64_t bytes, int frames) {
    graph::Executor executor(ctx);
    std::vector<double> copy, fill;
    for (int f = 0; f < frames + 2; ++f) {
        graph::RenderGraph g;
        struct Fill {
            graph::BufferHandle src;
        };
        const Fill& fd = g.add_pass<Fill>(
            "bandwidth.fill", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, Fill& d) { d.src = b.transfer_dst(b.create_buffer("bandwidth.src", {bytes})); },
            [bytes](const Fill& d, graph::PassContext& c) {
                vkCmdFillBuffer(c.cmd(), c.buffer(d.src), 0, bytes, 0x3f800000u);
            });
        struct Copy {
            graph::BufferHandle src, dst;
        };
        const Copy& cd = g.add_pass<Copy>(
            "bandwidth.copy", graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, Copy& d) {
                d.src = b.transfer_src(fd.src);
                d.dst = b.transfer_dst(b.create_buffer("bandwidth.dst", {bytes}));
            },
            [bytes](const Copy& d, graph::PassContext& c) {
                const VkBufferCopy region{0, 0, bytes};
                vkCmdCopyBuffer(c.cmd(), c.buffer(d.src), c.buffer(d.dst), 1, &region);
            });
        g.mark_output(cd.dst);
        graph::CompiledGraph compiled = executor.compile(g);
        ctx.submit_and_wait([&](VkCommandBuffer cmd) { executor.execute(compiled, cmd); });
        const graph::FrameTimings& t = executor.timings();
        if (t.frame != executor.frame()) throw RuntimeError("komorebi-bench: bandwidth timestamps are missing");
        if (f < 2) continue;
        for (const graph::PassTiming& p : t.passes)
            (p.name == "bandwidth.copy" ? copy : fill).push_back(p.gpu_ms);
    }
    Bandwidth bw;
    bw.bytes = bytes;
    bw.copy_ms = profile::summarize(copy);
    bw.fill_ms = profile::summarize(fill);
    bw.copy_gbps = bw.copy_ms.median > 0 ? 2.0 * double(bytes) / (bw.copy_ms.median * 1e6) : 0;
    bw.fill_gbps = bw.fill_ms.median > 0 ? double(bytes) / (bw.fill_ms.median * 1e6) : 0;
    return bw;
}

double pass_bytes(const std::string& pass, const LightSpace& ls, uint64_t ground_px) {
    const double texels = double(ls.width) * ls.height;
    // Bytes per texel read + written, by what the pass declares (formats in the pass headers):
    // sun map RGBA32F 16 + nearest R32F 4; row sums and SAT RGBA32UI 16; V R32F 4.
    static const std::map<std::string, double> per_texel{
        {"sun", 16 + 4},                      // writes the sun map and nearest depth
        {"kernel.sat_rows", 16 + 16},         // sun map -> row sums
        {"kernel.sat_columns", 16 + 16},      // row sums -> SAT
        {"kernel.sat", 16 + 16 + 4},          // SAT + row sums -> V
        {"kernel.brute", 16 + 16 + 4},        // SAT + sun map -> V
        {"kernel.pcss", 4 + 4},               // nearest -> V
        {"kernel.separable_h", 16 + 16 + 16}, // SAT + sun map -> one RGBA32F row image (two above rank 4)
        {"kernel.separable_v", 16 + 16 + 16 + 4},
        {"kernel.layered_combine", 4 + 4}, // per slab V_k -> V (times the slab count below)
    };
    if (pass == "ground_map") return 8.0 * double(ground_px);
    auto it = per_texel.find(pass);
    if (it != per_texel.end()) return it->second * texels;
    // Layered slab passes "kernel.layered_rows.3" move what their sat counterparts move.
    if (pass.rfind("kernel.layered_rows.", 0) == 0 || pass.rfind("kernel.layered_columns.", 0) == 0) return 32 * texels;
    if (pass.rfind("kernel.layered_spans.", 0) == 0) return 36 * texels;
    if (pass == "sun.layers") return 16 * texels; // at least one slab map written
    return 0;
}

} // namespace kmr::bench
