#include "camera_path.hpp"

#include <cmath>

namespace kmr::walkthrough {

namespace {

/// The default close-up, held still.
Camera fixed(const samples::CanopyView& view, double) {
    return samples::close_up_camera(view);
}

/// Circles the spots at 3 m and eye height, one turn a minute, looking at them.
Camera orbit(const samples::CanopyView& view, double seconds) {
    const double a = 2.0 * M_PI * seconds / 60.0;
    const glm::dvec3 side = glm::cross(view.away, glm::dvec3(0, 1, 0));
    Camera c;
    c.position = view.focus + 3.0 * (std::cos(a) * view.away + std::sin(a) * side) + glm::dvec3(0, 1.6, 0);
    c.target = view.focus;
    c.vertical_fov_deg = 55.0;
    return c;
}

/// Walks from 7 m beyond the spots toward the trunk and back (20 s each way), looking
/// at the ground 2.5 m ahead.
Camera walk(const samples::CanopyView& view, double seconds) {
    const double phase = std::fmod(seconds, 40.0) / 20.0;
    const double s = phase < 1.0 ? phase : 2.0 - phase;  // 0 -> 1 -> 0
    const double eased = 0.5 - 0.5 * std::cos(M_PI * s); // no jerk at the turns
    const double distance = 7.0 - 6.0 * eased;           // metres beyond the focus
    Camera c;
    c.position = view.focus + distance * view.away + glm::dvec3(0, 1.6, 0);
    c.target = c.position - 2.5 * view.away - glm::dvec3(0, 1.6, 0);
    c.vertical_fov_deg = 60.0;
    return c;
}

struct Named {
    const char* name;
    CameraPath path;
};
constexpr Named kPaths[] = {{"fixed", fixed}, {"orbit", orbit}, {"walk", walk}};

} // namespace

CameraPath find_camera_path(const std::string& name) {
    for (const Named& p : kPaths)
        if (name == p.name) return p.path;
    return nullptr;
}

std::string camera_path_names() {
    std::string names;
    for (const Named& p : kPaths)
        names += (names.empty() ? "" : ", ") + std::string(p.name);
    return names;
}

} // namespace kmr::walkthrough
