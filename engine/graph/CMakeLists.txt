# placeholder until the module lands
add_library(komorebi_graph INTERFACE)
add_library(komorebi::graph ALIAS komorebi_graph)
