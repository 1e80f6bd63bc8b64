# komorebi_profile: timing statistics and the frame-profile JSON. No Vulkan dependency;
# the render graph feeds it GPU timestamp results.
add_library(komorebi_profile src/stats.cpp src/frame_profile.cpp)
add_library(komorebi::profile ALIAS komorebi_profile)
target_include_directories(komorebi_profile PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(komorebi_profile PUBLIC komorebi::base PRIVATE nlohmann_json::nlohmann_json)
komorebi_warnings(komorebi_profile)
