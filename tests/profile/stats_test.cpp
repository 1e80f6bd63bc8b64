#include "komorebi/profile/frame_profile.hpp"

#include <gtest/gtest.h>

using kmr::profile::summarize;

TEST(Stats, OddEvenAndEmpty) {
    auto odd = summarize({5, 1, 3});
    EXPECT_EQ(odd.median, 3);
    EXPECT_EQ(odd.min, 1);
    EXPECT_EQ(odd.max, 5);
    auto even = summarize({4, 1, 3, 2});
    EXPECT_DOUBLE_EQ(even.median, 2.5);
    EXPECT_DOUBLE_EQ(even.mean, 2.5);
    EXPECT_EQ(summarize({}).count, 0u);
}

TEST(Stats, P95IsNearestRank) {
    std::vector<double> v;
    for (int i = 1; i <= 100; ++i)
        v.push_back(i);
    EXPECT_EQ(summarize(v).p95, 95);
    EXPECT_EQ(summarize({7}).p95, 7);
}

TEST(FrameProfile, JsonHasTheContractKeys) {
    kmr::profile::FrameProfile p;
    p.add_frame({{"sun", 2.0}, {"kernel", 10.0}}, 20.0);
    p.add_frame({{"sun", 4.0}, {"kernel", 12.0}, {"lighting", 1.0}}, 22.0);
    std::string j = p.to_json("llvmpipe", "sat");
    for (const char* key : {"\"device\": \"llvmpipe\"", "\"frames\": 2", "\"method\": \"sat\"", "\"passes\"",
                            "\"gpu_ms_median\": 3.0", "\"gpu_ms_min\": 2.0", "\"total_gpu_ms_median\": 14.5"})
        EXPECT_NE(j.find(key), std::string::npos) << key << "\n" << j;
    EXPECT_EQ(p.pass("lighting").count, 1u);
}

TEST(FrameProfile, ChromeTraceLaysPassesOutPerFrame) {
    kmr::profile::FrameProfile p;
    p.add_frame_passes(
        std::vector<std::pair<std::string, double>>{{"sun", 2.0}, {"kernel.sat_rows", 1.0}, {"kernel.sat", 3.0}}, 10.0);
    p.add_frame_passes(std::vector<std::pair<std::string, double>>{{"sun", 2.5}, {"kernel.sat", 3.5}}, 12.0);
    EXPECT_EQ(p.pass("kernel").count, 2u);
    EXPECT_DOUBLE_EQ(p.pass("kernel").min, 3.5); // 1 + 3 in frame 0, 3.5 in frame 1
    const std::string t = p.to_chrome_trace("llvmpipe");
    for (const char* key : {"\"traceEvents\"", "\"ph\": \"X\"", "\"name\": \"kernel.sat_rows\"",
                            "\"name\": \"frame 1\"", "\"ts\": 10000.0", "\"dur\": 3000.0"})
        EXPECT_NE(t.find(key), std::string::npos) << key << "\n" << t;
}
