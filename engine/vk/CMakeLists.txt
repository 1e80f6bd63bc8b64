# placeholder until the module lands
add_library(komorebi_vk INTERFACE)
add_library(komorebi::vk ALIAS komorebi_vk)
