# What every module wrapper shares: the topic set and the parameter-table helper.
add_library(dc_flight_topics INTERFACE)
target_link_libraries(dc_flight_topics INTERFACE dc_core dc_msg)

dc_add_subdirectories()

# The whole stack as the application links it: topics, modules, HAL bridge, console command.
add_library(dc_flight_stack STATIC flight_stack.cpp)
target_link_libraries(dc_flight_stack PUBLIC dc_mod_estimator dc_mod_control dc_mod_land_detector
  dc_mod_position_control dc_mod_sonar_landing dc_mod_detection dc_mod_tracking dc_mod_gimbal
  dc_mod_following dc_mod_mission dc_mod_failsafe dc_mod_mavlink)
dc_firmware_target(dc_flight_stack)
