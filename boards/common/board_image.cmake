# dc_board_image(TARGET LINKER_SCRIPT FLASH_KIB RAM_KIB): links a board executable as a
# bare-metal image with its linker script, writes a link map beside it, and prints the size
# report after every build.
function(dc_board_image target linker_script flash_kib ram_kib)
  set_target_properties(${target} PROPERTIES SUFFIX ".elf" LINK_DEPENDS
    "${linker_script};${PROJECT_SOURCE_DIR}/boards/common/sections.ld")
  target_link_options(${target} PRIVATE
    -T${linker_script}
    -L${PROJECT_SOURCE_DIR}/boards/common
    -Wl,-Map=$<TARGET_FILE_DIR:${target}>/${target}.map
    -Wl,--cref
    -Wl,--print-memory-usage
    -Wl,--no-warn-rwx-segments)
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DSIZE_TOOL=${CMAKE_SIZE} -DELF=$<TARGET_FILE:${target}>
            -DFLASH_KIB=${flash_kib} -DRAM_KIB=${ram_kib}
            -P ${PROJECT_SOURCE_DIR}/boards/common/size_report.cmake
    VERBATIM)
endfunction()
