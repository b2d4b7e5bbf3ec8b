add_library(dc_core STATIC
  console.cpp
  crc32.cpp
  format.cpp
  log.cpp
  param_storage.cpp
  params.cpp
  param_set.cpp
  printer.cpp
  scheduler.cpp
  topic.cpp
  builtin_commands.cpp
  can_command.cpp
  listener_command.cpp
  param_command.cpp
  top_command.cpp
  ulog_logger.cpp
  ulog_writer.cpp
)
target_link_libraries(dc_core PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_core)
