dc_add_test(mavlink_codec_tests SOURCES codec_golden_test.cpp parser_errors_test.cpp signing_test.cpp LIBS dc_mavlink)

# The golden frames in golden_frames.inc are node-mavlink's: this checks the committed file is
# still exactly what node-mavlink computes.
find_program(DC_NODE node)
if(DC_NODE AND EXISTS ${PROJECT_SOURCE_DIR}/node_modules/node-mavlink)
  add_test(NAME mavlink.golden_frames_fresh
           COMMAND ${DC_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/golden_frames.js --check ${CMAKE_CURRENT_SOURCE_DIR}/golden_frames.inc)
  set_tests_properties(mavlink.golden_frames_fresh PROPERTIES LABELS unit TIMEOUT 60)
else()
  dc_missing_tool_test(mavlink_golden_frames "node and node_modules/node-mavlink (scripts/install-deps.sh)" unit)
endif()
