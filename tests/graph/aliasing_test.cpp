// Transient aliasing: lifetimes never overlap inside a block, bytes saved are reported,
// and the first use of reused memory waits for its previous user. Includes randomised
// graphs checked against those invariants.

#include "graph_test_util.hpp"

#include <random>

using namespace kmr::graph;
using namespace kmr::graph::test;

namespace {

// A chain t1 -> t2 -> t3 -> out of equal-sized images.
CompiledGraph chain(const CompileOptions& options) {
    RenderGraph g;
    ImageHandle t1, t2, t3, out;
    g.add_pass(
        "a", PassKind::Compute, [&](PassBuilder& b) { t1 = b.write_storage(b.create_image("t1", kColor)); }, no_op);
    g.add_pass(
        "b", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t1, Shader::Compute);
            t2 = b.write_storage(b.create_image("t2", kColor));
        },
        no_op);
    g.add_pass(
        "c", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t2, Shader::Compute);
            t3 = b.write_storage(b.create_image("t3", kColor));
        },
        no_op);
    g.add_pass(
        "d", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(t3, Shader::Compute);
            out = b.write_storage(b.create_image("out", kColor));
        },
        no_op);
    g.mark_output(out);
    return g.compile(options);
}

// "p3" (appending avoids a GCC 12 -Wrestrict false positive on "p" + std::to_string).
std::string name(const char* prefix, int index) {
    return std::string(prefix).append(std::to_string(index));
}

// Checks every aliasing invariant of a compiled graph.
void check_aliasing(const CompiledGraph& c) {
    VkDeviceSize unaliased = 0, aliased = 0;
    for (uint32_t i = 0; i < c.resources.size(); ++i) {
        const CompiledResource& r = c.resources[i];
        if (r.decl.imported || !r.used()) {
            EXPECT_EQ(r.block, -1) << r.decl.name;
            continue;
        }
        ASSERT_GE(r.block, 0) << r.decl.name;
        const MemoryBlock& block = c.blocks[size_t(r.block)];
        EXPECT_GE(block.size, r.requirements.size) << r.decl.name;
        EXPECT_EQ(block.alignment % r.requirements.alignment, 0u) << r.decl.name;
        EXPECT_NE(block.memory_type_bits & r.requirements.memory_type_bits, 0u) << r.decl.name;
        EXPECT_NE(std::find(block.resources.begin(), block.resources.end(), i), block.resources.end());
        unaliased += r.requirements.size;
    }
    for (const MemoryBlock& block : c.blocks) {
        aliased += block.size;
        for (size_t i = 0; i < block.resources.size(); ++i)
            for (size_t j = i + 1; j < block.resources.size(); ++j) {
                const CompiledResource& a = c.resources[block.resources[i]];
                const CompiledResource& b = c.resources[block.resources[j]];
                EXPECT_TRUE(a.last < b.first || b.last < a.first)
                    << "'" << a.decl.name << "' [" << a.first << ", " << a.last << "] and '" << b.decl.name << "' ["
                    << b.first << ", " << b.last << "] share a block";
                EXPECT_EQ(a.decl.type, b.decl.type);
            }
    }
    EXPECT_EQ(c.memory.unaliased_bytes, unaliased);
    EXPECT_EQ(c.memory.aliased_bytes, aliased);
    EXPECT_LE(c.memory.aliased_bytes, c.memory.unaliased_bytes);
}

// Every image barrier's old layout is the layout the previous one left it in.
void check_layout_chain(const CompiledGraph& c) {
    std::vector<VkImageLayout> layout(c.resources.size(), VK_IMAGE_LAYOUT_UNDEFINED);
    for (uint32_t i = 0; i < c.resources.size(); ++i)
        if (c.resources[i].decl.imported) layout[i] = c.resources[i].decl.initial.layout;
    auto follow = [&](const Barriers& barriers) {
        for (const ImageBarrier& b : barriers.images) {
            if (!c.resources[b.resource].decl.imported && b.old_layout == VK_IMAGE_LAYOUT_UNDEFINED)
                layout[b.resource] = VK_IMAGE_LAYOUT_UNDEFINED; // a transient starts over
            EXPECT_EQ(b.old_layout, layout[b.resource]) << to_string(c, b);
            layout[b.resource] = b.new_layout;
        }
    };
    for (uint32_t p : c.order) {
        follow(c.passes[p].barriers);
        for (const AccessDecl& a : c.passes[p].accesses) {
            const CompiledResource& r = c.resources[a.resource];
            if (r.decl.type == ResourceType::Image) {
                EXPECT_EQ(layout[a.resource], layout_for(a.access, r.decl.image.format))
                    << c.passes[p].name << " uses '" << r.decl.name << "' in the wrong layout";
            }
        }
    }
    follow(c.final_barriers);
}

} // namespace

TEST(GraphAliasing, ChainSharesMemoryBetweenDisjointLifetimes) {
    CompiledGraph c = chain(mock_options());
    const VkDeviceSize size = 64 * 64 * 8;
    EXPECT_EQ(c.resources[c.find_resource("t1")].first, 0);
    EXPECT_EQ(c.resources[c.find_resource("t1")].last, 1);
    EXPECT_EQ(c.resources[c.find_resource("out")].last, 4); // outputs live to the end
    ASSERT_EQ(c.blocks.size(), 2u);
    EXPECT_EQ(c.resources[c.find_resource("t1")].block, c.resources[c.find_resource("t3")].block);
    EXPECT_EQ(c.resources[c.find_resource("t2")].block, c.resources[c.find_resource("out")].block);
    EXPECT_EQ(c.memory.unaliased_bytes, 4 * size);
    EXPECT_EQ(c.memory.aliased_bytes, 2 * size);
    EXPECT_EQ(c.memory.saved_bytes(), 2 * size);
    EXPECT_NE(to_text(c).find("saved " + std::to_string(2 * size)), std::string::npos);
    check_aliasing(c);
}

TEST(GraphAliasing, FirstUseOfReusedMemoryWaitsForThePreviousUser) {
    CompiledGraph c = chain(mock_options());
    // t3 reuses t1's memory: its transition waits for t1's last use (sampled in pass b).
    const Barriers& before_c = c.passes[c.find_pass("c")].barriers;
    const uint32_t t3 = c.find_resource("t3");
    auto it = std::find_if(before_c.images.begin(), before_c.images.end(),
                           [&](const ImageBarrier& b) { return b.resource == t3; });
    ASSERT_NE(it, before_c.images.end());
    EXPECT_EQ(it->old_layout, VK_IMAGE_LAYOUT_UNDEFINED);
    EXPECT_EQ(it->src_stages, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
    EXPECT_EQ(it->src_access, VK_ACCESS_2_NONE); // t1 was last read, not written
}

TEST(GraphAliasing, FirstUseWaitsForEveryEarlierUserItOverlaps) {
    // big (last copied from, in a transfer pass), then small, then big again in one block:
    // every member is bound at offset 0, so the second big image also overlaps the first
    // one's bytes that the small one never covered, and must wait for that copy too.
    RenderGraph g;
    const ImageDesc small{16, 16, kColor.format};
    ImageHandle first, second, third;
    BufferHandle out;
    g.add_pass(
        "write_first", PassKind::Compute,
        [&](PassBuilder& b) {
            first = b.write_storage(b.create_image("first", kColor));
            out = b.write_storage(b.create_buffer("out", {4096}));
        },
        no_op);
    g.add_pass(
        "copy_first", PassKind::Transfer,
        [&](PassBuilder& b) {
            b.transfer_src(first);
            out = b.transfer_dst(out);
        },
        no_op);
    g.add_pass(
        "write_second", PassKind::Compute,
        [&](PassBuilder& b) {
            second = b.write_storage(b.create_image("second", small));
            out = b.write_storage(out);
        },
        no_op);
    g.add_pass(
        "read_second", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(second, Shader::Compute);
            out = b.write_storage(out);
        },
        no_op);
    g.add_pass(
        "write_third", PassKind::Compute,
        [&](PassBuilder& b) {
            third = b.write_storage(b.create_image("third", kColor));
            out = b.write_storage(out);
        },
        no_op);
    g.add_pass(
        "read_third", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(third, Shader::Compute);
            out = b.write_storage(out);
        },
        no_op);
    g.mark_output(out);
    const CompiledGraph c = g.compile(mock_options());
    const uint32_t t1 = c.find_resource("first"), t2 = c.find_resource("second"), t3 = c.find_resource("third");
    ASSERT_EQ(c.resources[t1].block, c.resources[t2].block) << to_text(c);
    ASSERT_EQ(c.resources[t1].block, c.resources[t3].block) << to_text(c);
    const Barriers& before = c.passes[c.find_pass("write_third")].barriers;
    auto it = std::find_if(before.images.begin(), before.images.end(),
                           [&](const ImageBarrier& b) { return b.resource == t3; });
    ASSERT_NE(it, before.images.end());
    EXPECT_NE(it->src_stages & access_info(Access::TransferSrc).stages, 0u) << to_string(c, *it);
    EXPECT_NE(it->src_stages & VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, 0u) << to_string(c, *it);
    check_aliasing(c);
}

TEST(GraphAliasing, DisabledAliasingGivesOneBlockPerTransient) {
    CompileOptions options = mock_options();
    options.alias = false;
    CompiledGraph c = chain(options);
    EXPECT_EQ(c.blocks.size(), 4u);
    EXPECT_EQ(c.memory.saved_bytes(), 0u);
    check_aliasing(c);
}

TEST(GraphAliasing, IncompatibleMemoryTypesDoNotShare) {
    CompileOptions options = mock_options();
    options.image_requirements = [](const ImageDesc& d) {
        // Pretend storage images and sampled-only images live in different heaps.
        uint32_t bits = (d.usage & VK_IMAGE_USAGE_SAMPLED_BIT) ? 0x1 : 0x2;
        return MemoryRequirements{VkDeviceSize(d.width) * d.height * 8, 256, bits};
    };
    CompiledGraph c = chain(options);
    // t1..t3 are sampled (bit 1), out is storage only (bit 2).
    EXPECT_NE(c.resources[c.find_resource("t2")].block, c.resources[c.find_resource("out")].block);
    check_aliasing(c);
}

TEST(GraphAliasing, ExactSizeMatchIsPreferred) {
    RenderGraph g;
    ImageHandle big, small, reuse, out1, out2;
    g.add_pass(
        "a", PassKind::Compute,
        [&](PassBuilder& b) {
            big = b.write_storage(b.create_image("big", {128, 128, VK_FORMAT_R32_SFLOAT}));
            small = b.write_storage(b.create_image("small", {64, 64, VK_FORMAT_R32_SFLOAT}));
        },
        no_op);
    g.add_pass(
        "b", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(big, Shader::Compute);
            b.sample(small, Shader::Compute);
            out1 = b.write_storage(b.create_image("out1", {8, 8, VK_FORMAT_R32_SFLOAT}));
        },
        no_op);
    g.add_pass(
        "c", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(out1, Shader::Compute);
            reuse = b.write_storage(b.create_image("reuse", {64, 64, VK_FORMAT_R32_SFLOAT}));
        },
        no_op);
    g.add_pass(
        "d", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(reuse, Shader::Compute);
            out2 = b.write_storage(b.create_image("out2", {8, 8, VK_FORMAT_R32_SFLOAT}));
        },
        no_op);
    g.mark_output(out2);
    CompiledGraph c = g.compile(mock_options());
    // 'reuse' fits in both freed blocks; it takes the one of exactly its size.
    EXPECT_EQ(c.resources[c.find_resource("reuse")].block, c.resources[c.find_resource("small")].block);
    check_aliasing(c);
}

TEST(GraphAliasing, RandomGraphsNeverAliasLiveResources) {
    std::mt19937 rng(1234);
    const VkFormat formats[] = {VK_FORMAT_R8_UNORM, VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32_SFLOAT};
    const uint32_t sizes[] = {16, 32, 64};
    for (int trial = 0; trial < 200; ++trial) {
        RenderGraph g;
        std::vector<ImageHandle> images;
        std::vector<BufferHandle> buffers;
        const int passes = 2 + int(rng() % 12);
        for (int p = 0; p < passes; ++p) {
            g.add_pass(
                name("p", p), PassKind::Compute,
                [&](PassBuilder& b) {
                    std::vector<uint32_t> used;
                    auto fresh = [&](uint32_t index) {
                        if (std::find(used.begin(), used.end(), index) != used.end()) return false;
                        used.push_back(index);
                        return true;
                    };
                    // Read a few earlier images and buffers (latest versions only).
                    for (int k = 0; k < 2 && !images.empty(); ++k) {
                        ImageHandle& h = images[rng() % images.size()];
                        if (fresh(h.index)) b.sample(h, Shader::Compute);
                    }
                    if (!buffers.empty() && rng() % 2) {
                        BufferHandle& h = buffers[rng() % buffers.size()];
                        if (fresh(h.index)) b.read_storage(h);
                    }
                    // Overwrite an earlier image now and then, else create a new one.
                    if (!images.empty() && rng() % 4 == 0) {
                        ImageHandle& h = images[rng() % images.size()];
                        if (fresh(h.index)) h = b.write_storage(h);
                    }
                    const uint32_t s = sizes[rng() % 3];
                    ImageHandle img = b.create_image(name("i", p), {s, s, formats[rng() % 3]});
                    used.push_back(img.index);
                    images.push_back(b.write_storage(img));
                    if (rng() % 3 == 0) {
                        BufferHandle buf = b.create_buffer(name("b", p), {256u * (1 + rng() % 4)});
                        used.push_back(buf.index);
                        buffers.push_back(b.write_storage(buf));
                    }
                    if (rng() % 7 == 0) b.side_effect();
                },
                no_op);
        }
        g.mark_output(images.back());
        if (rng() % 2 && images.size() > 2) g.mark_output(images[images.size() / 2]);
        CompiledGraph c = g.compile(mock_options());
        SCOPED_TRACE("trial " + std::to_string(trial) + "\n" + to_text(c));
        check_aliasing(c);
        check_layout_chain(c);
        if (HasFailure()) return;
    }
}

TEST(GraphAliasing, ALargerTransientGrowsAFreeBlockInsteadOfTakingANewOne) {
    // small (64 x 64) then, after it ends, big (128 x 128): one block grown to big's size, not
    // two; the busiest pass holds big alone, so that is also the floor.
    RenderGraph g;
    ImageHandle small, big, out;
    g.add_pass(
        "a", PassKind::Compute, [&](PassBuilder& b) { small = b.write_storage(b.create_image("small", kColor)); },
        no_op);
    g.add_pass(
        "b", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(small, Shader::Compute);
            out = b.write_storage(b.create_image("out", kMask));
        },
        no_op);
    g.add_pass(
        "c", PassKind::Compute,
        [&](PassBuilder& b) {
            big = b.write_storage(b.create_image("big", {128, 128, kColor.format}));
        },
        no_op);
    g.add_pass(
        "d", PassKind::Compute,
        [&](PassBuilder& b) {
            b.sample(big, Shader::Compute);
            out = b.write_storage(out);
        },
        no_op);
    g.mark_output(out);
    const CompiledGraph c = g.compile(mock_options());
    const VkDeviceSize small_bytes = 64 * 64 * 8, big_bytes = 128 * 128 * 8, out_bytes = 64 * 64 * 1;
    EXPECT_EQ(c.resources[c.find_resource("small")].block, c.resources[c.find_resource("big")].block);
    EXPECT_EQ(c.memory.unaliased_bytes, small_bytes + big_bytes + out_bytes);
    EXPECT_EQ(c.memory.aliased_bytes, big_bytes + out_bytes);
    EXPECT_EQ(c.memory.peak_live_bytes, big_bytes + out_bytes);
    check_aliasing(c);
}
