# Google Benchmark executable (not a CTest entry: timings are measured, never asserted).
find_package(benchmark REQUIRED)
add_executable(bench_flight flight_bench.cpp nav_bench.cpp)
target_link_libraries(bench_flight PRIVATE dc_tracking_algo dc_detection_algo dc_gimbal_algo dc_control_algo dc_estimator_algo benchmark::benchmark)
dc_host_target(bench_flight)
