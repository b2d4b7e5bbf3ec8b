# What every module wrapper shares: the topic set and the parameter-table helper.
add_library(dc_flight_topics INTERFACE)
target_link_libraries(dc_flight_topics INTERFACE dc_core dc_msg)

dc_add_subdirectories()
