# Included by CTest after gtest_discover_tests has declared the soak tests
# (their names are known only then): no ASan quarantine for them
# (tests/CMakeLists.txt says why).
set_tests_properties(ReloadSoak.ThousandRebuildsLeakNothing PROPERTIES
  ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::quarantine_size_mb=0")
