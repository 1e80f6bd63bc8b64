// pass_traffic: the bytes each running pass touches, from its declared accesses.

#include "graph_test_util.hpp"
#include "komorebi/graph/traffic.hpp"

using namespace kmr::graph;
using namespace kmr::graph::test;

TEST(GraphTraffic, CountsEachResourceReadOrWrittenOnceWhole) {
    const std::vector<PassTraffic> t = pass_traffic(small_frame());
    const uint64_t texels = 64 * 64;
    ASSERT_EQ(t.size(), 4u) << "the culled pass (debug) moves nothing";
    EXPECT_EQ(t[0].name, "sun");
    EXPECT_EQ(t[0].bytes_read, 0u); // cleared, not loaded
    EXPECT_EQ(t[0].bytes_written, texels * 4);
    EXPECT_EQ(t[1].name, "kernel");
    EXPECT_EQ(t[1].bytes_read, texels * 4);
    EXPECT_EQ(t[1].bytes_written, texels * 1);
    EXPECT_EQ(t[2].name, "refine"); // a storage write keeps what it does not overwrite
    EXPECT_EQ(t[2].bytes_read, texels * 1);
    EXPECT_EQ(t[2].bytes_written, texels * 1);
    EXPECT_EQ(t[3].name, "light");
    EXPECT_EQ(t[3].bytes_read, texels * 1);
    EXPECT_EQ(t[3].bytes_written, texels * 4);
}
