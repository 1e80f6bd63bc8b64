#pragma once
// Helpers shared by the scene tests: test data paths, temporary files, 2D coverage.

#include "komorebi/scene/scene.hpp"

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

namespace kmr::scene::test {

/// Path of a file in tests/data (compiled in by komorebi_add_test; KOMOREBI_TEST_DATA
/// in the environment overrides it).
inline std::string data_path(const std::string& name) {
    const char* env = std::getenv("KOMOREBI_TEST_DATA");
#ifdef KOMOREBI_TEST_DATA_DIR
    const std::string dir = env ? env : KOMOREBI_TEST_DATA_DIR;
#else
    const std::string dir = env ? env : "tests/data";
#endif
    return (std::filesystem::path(dir) / name).string();
}

/// A fresh directory for this test's output files.
inline std::filesystem::path temp_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "komorebi_scene_tests" /
                                      (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// Barycentric coordinates of (x, z) in the x/z projection of triangle abc; all >= 0
/// means inside. Returns false for a degenerate projection.
inline bool barycentric_xz(glm::vec3 a, glm::vec3 b, glm::vec3 c, float x, float z, glm::vec3& w) {
    const float d = (b.z - c.z) * (a.x - c.x) + (c.x - b.x) * (a.z - c.z);
    if (std::abs(d) < 1e-12f) return false;
    w.x = ((b.z - c.z) * (x - c.x) + (c.x - b.x) * (z - c.z)) / d;
    w.y = ((c.z - a.z) * (x - c.x) + (a.x - c.x) * (z - c.z)) / d;
    w.z = 1.0f - w.x - w.y;
    return true;
}

/// How many triangles of `mesh` contain (x, z) in their x/z projection.
inline int coverage_xz(const Mesh& mesh, float x, float z) {
    int n = 0;
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        glm::vec3 w;
        if (barycentric_xz(mesh.positions[mesh.indices[t]], mesh.positions[mesh.indices[t + 1]],
                           mesh.positions[mesh.indices[t + 2]], x, z, w) &&
            w.x >= 0 && w.y >= 0 && w.z >= 0)
            ++n;
    }
    return n;
}

} // namespace kmr::scene::test
