#include "passes/work_list.hpp"

#include <vector>

namespace kmr {

graph::BufferHandle add_work_lists(graph::RenderGraph& graph, std::string pass, std::string buffer, VkDeviceSize bytes,
                                   uint32_t heads) {
    struct Data {
        graph::BufferHandle lists;
    };
    std::vector<uint32_t> empty;
    for (uint32_t h = 0; h < heads; ++h)
        empty.insert(empty.end(), {0, 1, 1, 0});
    return graph
        .add_pass<Data>(
            std::move(pass), graph::PassKind::Transfer,
            [&](graph::PassBuilder& b, Data& d) {
                d.lists = b.transfer_dst(b.create_buffer(std::move(buffer), {bytes}));
            },
            [empty](const Data& d, graph::PassContext& c) {
                vkCmdUpdateBuffer(c.cmd(), c.buffer(d.lists), 0, empty.size() * sizeof(uint32_t), empty.data());
            })
        .lists;
}

} // namespace kmr
