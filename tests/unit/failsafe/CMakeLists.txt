dc_add_test(test_failsafe SOURCES failsafe_policy_test.cpp condition_monitor_test.cpp return_planner_test.cpp frozen_reading_test.cpp
            failsafe_module_test.cpp LIBS dc_mod_failsafe)
