# placeholder until the module lands
add_library(komorebi_sun INTERFACE)
add_library(komorebi::sun ALIAS komorebi_sun)
