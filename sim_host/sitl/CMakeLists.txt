add_library(dc_sitl_options STATIC options.cpp run_result.cpp)
target_include_directories(dc_sitl_options PUBLIC ${PROJECT_SOURCE_DIR})
dc_host_target(dc_sitl_options)
