# dronecourse-replay: a flight's CSV log (its raw IMU, fix and magnetometer columns) fed through
# the estimator on the host, as ArduPilot's Replay does, to reproduce or re-judge its estimates.
add_library(dc_replay STATIC csv_table.cpp estimator_replay.cpp)
target_link_libraries(dc_replay PUBLIC dc_mod_estimator dc_sim_world)
dc_host_target(dc_replay)
add_executable(dronecourse-replay replay_main.cpp)
target_link_libraries(dronecourse-replay PRIVATE dc_replay)
dc_host_target(dronecourse-replay)
set_target_properties(dronecourse-replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/sim_host)
