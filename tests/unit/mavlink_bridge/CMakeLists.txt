# The HIL's MAVLink bridge (sim_host/hil/mavlink_bridge.cpp) between fake streams, on frames
# node-mavlink computed (tests/unit/mavlink/golden_frames.inc).
dc_add_test(mavlink_bridge_tests SOURCES mavlink_bridge_test.cpp ${PROJECT_SOURCE_DIR}/sim_host/hil/mavlink_bridge.cpp
  LIBS dc_mavlink)
