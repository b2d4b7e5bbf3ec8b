add_library(dc_app STATIC
  flight_app.cpp
  system_params.cpp
  task_table.cpp
)
target_link_libraries(dc_app PUBLIC dc_core dc_hal dc_flight_stack)
dc_firmware_target(dc_app)
