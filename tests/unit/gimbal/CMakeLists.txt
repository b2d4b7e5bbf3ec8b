dc_add_test(gimbal_unit_tests SOURCES cyphal_gimbal_test.cpp LIBS dc_gimbal)
