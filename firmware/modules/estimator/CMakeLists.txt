add_library(dc_estimator STATIC attitude_filter.cpp position_filter.cpp estimator_module.cpp estimator_params.cpp)
target_link_libraries(dc_estimator PUBLIC dc_core dc_msg Eigen3::Eigen)
dc_firmware_target(dc_estimator)
