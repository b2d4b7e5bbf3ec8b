add_library(dc_estimator_algo STATIC nav_filter.cpp nav_estimator.cpp)
target_link_libraries(dc_estimator_algo PUBLIC dc_hal Eigen3::Eigen)
dc_firmware_target(dc_estimator_algo)

add_library(dc_mod_estimator STATIC estimator_module.cpp)
target_link_libraries(dc_mod_estimator PUBLIC dc_estimator_algo dc_flight_topics)
dc_firmware_target(dc_mod_estimator)

# The board images are built for size (-Os), which leaves Eigen's fixed-size expressions as
# calls per coefficient; the navigation filter is the one hot loop of linear algebra, so it is
# optimised for speed on the boards (instructions per estimator tick, measured under QEMU with
# -icount, in the README).
if(CMAKE_CROSSCOMPILING)
  target_compile_options(dc_estimator_algo PRIVATE -O2)
endif()
