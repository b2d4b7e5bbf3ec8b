dc_add_subdirectories()
