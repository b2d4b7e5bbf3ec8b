# Data types beyond those of the sonar and gimbal: the ones a vehicle whose IMU, position fix, ESCs
# and camera sit on CAN needs (the HIL set-up), each bit-exact with its definition under dsdl/.
add_library(dc_cyphal_types STATIC actuator_setpoint.cpp detection.cpp float16.cpp local_fix.cpp source_ts.cpp target_estimate.cpp vector3_sample.cpp)
target_link_libraries(dc_cyphal_types PUBLIC dc_cyphal)
dc_firmware_target(dc_cyphal_types)
