# placeholder until the module lands
add_library(komorebi_reference INTERFACE)
add_library(komorebi::reference ALIAS komorebi_reference)
