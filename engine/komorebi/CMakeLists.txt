# placeholder until the module lands
add_library(komorebi_komorebi INTERFACE)
add_library(komorebi::komorebi ALIAS komorebi_komorebi)
