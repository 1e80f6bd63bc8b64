komorebi_add_test(NAME profile_tests SOURCES stats_test.cpp LIBS komorebi::profile LABELS unit)
