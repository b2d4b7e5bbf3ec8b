dc_add_test(sonar_unit_tests SOURCES cyphal_sonar_test.cpp LIBS dc_sonar)
