add_library(dc_hal INTERFACE)
target_include_directories(dc_hal INTERFACE ${PROJECT_SOURCE_DIR})
