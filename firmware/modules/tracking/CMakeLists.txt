# Kalman filter and the target model: header-only maths.
add_library(dc_tracking_algo INTERFACE)
target_link_libraries(dc_tracking_algo INTERFACE dc_hal Eigen3::Eigen)
target_compile_definitions(dc_tracking_algo INTERFACE EIGEN_NO_MALLOC)
