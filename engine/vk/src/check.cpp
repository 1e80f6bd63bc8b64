#include "komorebi/vk/check.hpp"

#include "komorebi/base/error.hpp"

#include <string>
#include <string_view>

namespace kmr::vk {

const char* result_name(VkResult result) {
    switch (result) {
#define KMR_CASE(r)                                                                                                    \
    case r:                                                                                                            \
        return #r;
        KMR_CASE(VK_SUCCESS)
        KMR_CASE(VK_NOT_READY)
        KMR_CASE(VK_TIMEOUT)
        KMR_CASE(VK_EVENT_SET)
        KMR_CASE(VK_EVENT_RESET)
        KMR_CASE(VK_INCOMPLETE)
        KMR_CASE(VK_SUBOPTIMAL_KHR)
        KMR_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        KMR_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        KMR_CASE(VK_ERROR_INITIALIZATION_FAILED)
        KMR_CASE(VK_ERROR_DEVICE_LOST)
        KMR_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        KMR_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        KMR_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        KMR_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        KMR_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        KMR_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        KMR_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        KMR_CASE(VK_ERROR_FRAGMENTED_POOL)
        KMR_CASE(VK_ERROR_UNKNOWN)
        KMR_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        KMR_CASE(VK_ERROR_SURFACE_LOST_KHR)
        KMR_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        KMR_CASE(VK_ERROR_OUT_OF_DATE_KHR)
        KMR_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        KMR_CASE(VK_ERROR_FRAGMENTATION)
        KMR_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        KMR_CASE(VK_PIPELINE_COMPILE_REQUIRED)
        KMR_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
        KMR_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
        KMR_CASE(VK_ERROR_INVALID_SHADER_NV)
        KMR_CASE(VK_ERROR_IMAGE_USAGE_NOT_SUPPORTED_KHR)
        KMR_CASE(VK_ERROR_VIDEO_PICTURE_LAYOUT_NOT_SUPPORTED_KHR)
        KMR_CASE(VK_ERROR_VIDEO_PROFILE_OPERATION_NOT_SUPPORTED_KHR)
        KMR_CASE(VK_ERROR_VIDEO_PROFILE_FORMAT_NOT_SUPPORTED_KHR)
        KMR_CASE(VK_ERROR_VIDEO_PROFILE_CODEC_NOT_SUPPORTED_KHR)
        KMR_CASE(VK_ERROR_VIDEO_STD_VERSION_NOT_SUPPORTED_KHR)
        KMR_CASE(VK_ERROR_INVALID_DRM_FORMAT_MODIFIER_PLANE_LAYOUT_EXT)
        KMR_CASE(VK_ERROR_NOT_PERMITTED_KHR)
        KMR_CASE(VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT)
        KMR_CASE(VK_THREAD_IDLE_KHR)
        KMR_CASE(VK_THREAD_DONE_KHR)
        KMR_CASE(VK_OPERATION_DEFERRED_KHR)
        KMR_CASE(VK_OPERATION_NOT_DEFERRED_KHR)
        KMR_CASE(VK_ERROR_COMPRESSION_EXHAUSTED_EXT)
#undef KMR_CASE
    default:
        return "VkResult(unknown)";
    }
}

VkResult check(VkResult result, const char* call) {
    if (result >= 0) return result;
    std::string_view name(call);
    // Report only the function name, not its argument list.
    if (auto paren = name.find('('); paren != std::string_view::npos) name = name.substr(0, paren);
    std::string message =
        std::string(name) + ": " + result_name(result) + " (" + std::to_string(static_cast<int>(result)) + ")";
    if (result == VK_ERROR_VALIDATION_FAILED_EXT)
        message += ": the validation layer refused the call; its messages above say why";
    throw RuntimeError(message);
}

} // namespace kmr::vk
