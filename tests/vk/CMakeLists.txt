komorebi_add_test(NAME vk_unit_tests SOURCES device_select_test.cpp check_test.cpp
  LIBS komorebi::vk LABELS unit)
komorebi_add_test(NAME vk_gpu_tests SOURCES context_test.cpp transfer_test.cpp compute_test.cpp
  LIBS komorebi::vk LABELS vk)
