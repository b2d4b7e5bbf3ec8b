# The registered CAN sensors' drivers (hal/can_sensors.hpp): the generic one-message driver and
# every sensor's SensorDriver (header only; the drivers' own libraries carry their sources).
add_library(dc_can_sensors INTERFACE)
target_link_libraries(dc_can_sensors INTERFACE dc_cyphal dc_cyphal_types dc_battery dc_sonar)
