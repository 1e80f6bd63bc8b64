#include "komorebi/harness/view_projection.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace kmr {

glm::dmat4 view_projection(const Camera& camera, double aspect, bool reversed_z, glm::dvec3 origin) {
    const glm::dmat4 view = glm::lookAt(camera.position - origin, camera.target - origin, glm::dvec3(0, 1, 0));
    // Vulkan's clip depth is [0, 1]: the _ZO projection (glm's default is OpenGL's [-1, 1]).
    // Reversed Z swaps the planes.
    const double fov = glm::radians(camera.vertical_fov_deg);
    glm::dmat4 proj = reversed_z ? glm::perspectiveRH_ZO(fov, aspect, kViewFar, kViewNear)
                                 : glm::perspectiveRH_ZO(fov, aspect, kViewNear, kViewFar);
    proj[1][1] *= -1.0; // Vulkan's clip space has y down
    return proj * view;
}

} // namespace kmr
