# placeholder until the module lands
add_library(komorebi_profile INTERFACE)
add_library(komorebi::profile ALIAS komorebi_profile)
