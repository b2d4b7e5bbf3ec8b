add_library(dc_sonar STATIC cyphal_sonar.cpp)
target_link_libraries(dc_sonar PUBLIC dc_cyphal)
dc_firmware_target(dc_sonar)
