# Pieces of the SITL that need neither the simulator nor the firmware: command line, results,
# the truth-based referee and its scoring of the navigation estimate.
add_library(dc_sitl_support STATIC batch_progress.cpp batch_workers.cpp estimation_math.cpp estimation_score.cpp options.cpp outcome.cpp referee.cpp run_result.cpp
            truth_history.cpp)
target_include_directories(dc_sitl_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dc_sitl_support PUBLIC Eigen3::Eigen)
dc_host_target(dc_sitl_support)

# The SITL executable: the simulator, the virtual CAN bus and its peripherals, the host HAL and
# the flight firmware in one process.
add_library(dc_sitl STATIC csv_log.cpp estimate_input.cpp mission_run.cpp sitl_vehicle.cpp ulog_file.cpp)
target_link_libraries(dc_sitl PUBLIC dc_sitl_support dc_sim_world dc_sim_can dc_sim_hal dc_socketcan dc_app dc_can_network dc_can_network_params dc_msg)
dc_host_target(dc_sitl)
add_executable(dronecourse-sitl sitl_main.cpp)
target_link_libraries(dronecourse-sitl PRIVATE dc_sitl dc_report)
dc_host_target(dronecourse-sitl)
if(DC_SITL_LTO_ACTIVE)  # (see DC_SITL_LTO in the top CMakeLists.txt)
  target_compile_options(dronecourse-sitl PRIVATE -flto=auto)
  target_link_options(dronecourse-sitl PRIVATE -flto=auto)
  set_target_properties(dronecourse-sitl PROPERTIES DC_LTO_LINK ON)
endif()
set_target_properties(dronecourse-sitl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim_host)
