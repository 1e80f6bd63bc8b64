#pragma once
// The bytes each pass of a compiled graph touches, from its declared accesses: every
// resource it reads counted once whole, every one it writes once whole (a write that keeps
// earlier contents also reads them). It is the least any device moves for the pass, so it
// sets a bandwidth bound that needs no device to run; a kernel that reads neighbourhoods
// reads more (from caches), and one that skips tiles writes less.

#include "komorebi/graph/compiled.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace kmr::graph {

struct PassTraffic {
    std::string name;
    uint64_t bytes_read = 0, bytes_written = 0;
};

/// The passes that run, in execution order. Images count all their mips; formats that
/// texel_bytes() does not know count 0.
std::vector<PassTraffic> pass_traffic(const CompiledGraph& graph);

} // namespace kmr::graph
