# snarc_fw_image(name LDSCRIPT script SOURCES ... [DEFINES ...]): one bare-metal ELF image
# linked with its own linker script, a map file and a .bin beside it.
set(SNARC_FW_IMAGES "")
set(SNARC_FW_IMAGE_TARGETS "")
function(snarc_fw_image name)
  cmake_parse_arguments(ARG "" "LDSCRIPT" "SOURCES;DEFINES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE fw_options m)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  get_filename_component(ld ${ARG_LDSCRIPT} ABSOLUTE)
  get_filename_component(ld_dir ${ld} DIRECTORY)
  target_link_options(${name} PRIVATE -T${ld} -L${ld_dir}
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS "${ld};${ld_dir}/cortex_m_sections.ld")
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> $<TARGET_FILE_DIR:${name}>/${name}.bin)
  set(SNARC_FW_IMAGES ${SNARC_FW_IMAGES} $<TARGET_FILE:${name}> PARENT_SCOPE)
  set(SNARC_FW_IMAGE_TARGETS ${SNARC_FW_IMAGE_TARGETS} ${name} PARENT_SCOPE)
endfunction()
