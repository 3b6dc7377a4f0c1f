# spoonful-avrsim: the real Uno image (built here by firmware/avr/build.sh, at 9600 and at
# 115200 baud) running on a simulated ATmega328P in simavr, its serial line on a pseudo-terminal.
# Needs the Debian packages simavr libsimavr-dev libelf-dev (pkg-config simavr simavrparts) and
# the AVR toolchain for the images. See docs/simavr.md.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(SIMAVR IMPORTED_TARGET simavr simavrparts)
endif()
find_library(SPOONFUL_LIBELF elf)
find_program(SPOONFUL_AVRSIM_AVR_GXX avr-g++)
find_program(SPOONFUL_AVRSIM_BASH bash)

set(_avrsim_missing "")
if(NOT SIMAVR_FOUND OR NOT SPOONFUL_LIBELF)
  set(_avrsim_missing "simavr or libelf not found (apt-get install simavr libsimavr-dev libelf-dev)")
elseif(NOT SPOONFUL_AVRSIM_AVR_GXX)
  set(_avrsim_missing "avr-g++ not found (apt-get install gcc-avr avr-libc arduino-core-avr)")
endif()
if(_avrsim_missing)
  message(WARNING "spoonful-avrsim is not built: ${_avrsim_missing}; tests/simavr will fail and say so")
  set(SPOONFUL_AVRSIM_MISSING "${_avrsim_missing}" CACHE INTERNAL "why spoonful-avrsim is not built")
  return()
endif()
set(SPOONFUL_AVRSIM_MISSING "" CACHE INTERNAL "why spoonful-avrsim is not built")

# The images, rebuilt when anything in the sketch folder changes.
set(SKETCH_DIR ${CMAKE_SOURCE_DIR}/firmware/spoonful)
file(GLOB_RECURSE _sketch_files CONFIGURE_DEPENDS ${SKETCH_DIR}/*.ino ${SKETCH_DIR}/*.h ${SKETCH_DIR}/*.cpp)
set(_build_sh ${CMAKE_SOURCE_DIR}/firmware/avr/build.sh)
set(SPOONFUL_AVRSIM_ELF_9600 ${CMAKE_CURRENT_BINARY_DIR}/uno9600/spoonful.ino.elf)
set(SPOONFUL_AVRSIM_ELF_115200 ${CMAKE_CURRENT_BINARY_DIR}/uno115200/spoonful.ino.elf)
add_custom_command(OUTPUT ${SPOONFUL_AVRSIM_ELF_9600}
  COMMAND ${SPOONFUL_AVRSIM_BASH} ${_build_sh} ${CMAKE_CURRENT_BINARY_DIR}/uno9600
  DEPENDS ${_sketch_files} ${_build_sh}
  COMMENT "Building the Uno image (9600 baud) for spoonful-avrsim")
add_custom_command(OUTPUT ${SPOONFUL_AVRSIM_ELF_115200}
  COMMAND ${CMAKE_COMMAND} -E env SPOONFUL_DEFINES=-DSPOONFUL_BAUD=115200
          ${SPOONFUL_AVRSIM_BASH} ${_build_sh} ${CMAKE_CURRENT_BINARY_DIR}/uno115200
  DEPENDS ${_sketch_files} ${_build_sh}
  COMMENT "Building the Uno image (115200 baud) for spoonful-avrsim")
add_custom_target(spoonful-avrsim-images ALL
  DEPENDS ${SPOONFUL_AVRSIM_ELF_9600} ${SPOONFUL_AVRSIM_ELF_115200})

add_executable(spoonful-avrsim
  avrsim_main.cpp harness_loop.h harness_loop.cpp
  figures_text.h figures_text.cpp
  uno_chip.h uno_chip.cpp uno_chip_eeprom.cpp uno_chip_figures.cpp uno_start.h uno_start.cpp
  uart_line.h uart_line.cpp
  servo_probe.h servo_probe.cpp
  zx_slave.h zx_slave.cpp
  switch_press.h switch_press.cpp
  twi_mend.h twi_mend.cpp
  person.h person.cpp
  elf_facts.h elf_facts.cpp
  simavr_api.h
  ${CMAKE_SOURCE_DIR}/firmware/host/pty.cpp
)
# firmware/host for pty.h and sim_person.h (spoonful-sim's pty and person-script parser);
# the sketch folder for uno_pins.h, the one pin table.
target_include_directories(spoonful-avrsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/firmware/host ${SKETCH_DIR})
target_compile_definitions(spoonful-avrsim PRIVATE
  SPOONFUL_AVRSIM_ELF_9600="${SPOONFUL_AVRSIM_ELF_9600}"
  SPOONFUL_AVRSIM_ELF_115200="${SPOONFUL_AVRSIM_ELF_115200}")
target_compile_options(spoonful-avrsim PRIVATE -Wall -Wextra)
target_link_libraries(spoonful-avrsim PRIVATE PkgConfig::SIMAVR ${SPOONFUL_LIBELF} spoonful_host)
add_dependencies(spoonful-avrsim spoonful-avrsim-images)
install(TARGETS spoonful-avrsim RUNTIME DESTINATION bin)

# spoonful-unoboot: an Uno with Arduino's optiboot for avrdude on a pty (docs/flashing.md);
# tests/simavr flashes the image above into it. Debian's prebuilt optiboot_atmega328.hex is
# 532 bytes (rebuilt with gcc-avr 5.4): it overflows the Uno's 512-byte boot section, its
# .version overwrites code at 0x7FFE and 20 bytes lie past the end of the flash. So optiboot
# is compiled here from the source the same package ships, with its Makefile's atmega328
# flags and three more -f options that bring it back to 500 bytes (as on a factory Uno).
set(_optiboot_src ${SPOONFUL_ARDUINO_AVR}/bootloaders/optiboot)
if(NOT SPOONFUL_ARDUINO_AVR)
  set(_optiboot_src /usr/share/arduino/hardware/arduino/avr/bootloaders/optiboot)
endif()
set(SPOONFUL_OPTIBOOT_HEX ${CMAKE_CURRENT_BINARY_DIR}/optiboot/optiboot_atmega328.hex)
find_program(SPOONFUL_AVR_GCC avr-gcc)
find_program(SPOONFUL_AVR_OBJCOPY avr-objcopy)
add_custom_command(OUTPUT ${SPOONFUL_OPTIBOOT_HEX}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/optiboot
  COMMAND ${SPOONFUL_AVR_GCC} -g -Wall -Os -fno-inline-small-functions -fno-split-wide-types
          -mrelax -fno-jump-tables -fno-tree-scev-cprop -fno-move-loop-invariants
          -mmcu=atmega328p -DF_CPU=16000000L -DLED_START_FLASHES=3 -DBAUD_RATE=115200
          -Wl,--section-start=.text=0x7e00 -Wl,--section-start=.version=0x7ffe
          -Wl,--relax -Wl,--gc-sections -nostartfiles -nostdlib
          -o ${CMAKE_CURRENT_BINARY_DIR}/optiboot/optiboot_atmega328.elf ${_optiboot_src}/optiboot.c
  COMMAND ${SPOONFUL_AVR_OBJCOPY} -j .text -j .data -j .version
          --set-section-flags .version=alloc,load -O ihex
          ${CMAKE_CURRENT_BINARY_DIR}/optiboot/optiboot_atmega328.elf ${SPOONFUL_OPTIBOOT_HEX}
  DEPENDS ${_optiboot_src}/optiboot.c
  COMMENT "Building the Uno's optiboot for spoonful-unoboot")
add_custom_target(spoonful-optiboot ALL DEPENDS ${SPOONFUL_OPTIBOOT_HEX})
add_executable(spoonful-unoboot boot_main.cpp harness_loop.h harness_loop.cpp boot_chip.h boot_chip.cpp
  uno_start.h uno_start.cpp
  uart_line.h uart_line.cpp
  twi_mend.h twi_mend.cpp zx_slave.h zx_slave.cpp ${CMAKE_SOURCE_DIR}/firmware/host/pty.cpp)
target_include_directories(spoonful-unoboot PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/firmware/host ${SKETCH_DIR})
target_compile_options(spoonful-unoboot PRIVATE -Wall -Wextra)
target_compile_definitions(spoonful-unoboot PRIVATE SPOONFUL_OPTIBOOT_HEX="${SPOONFUL_OPTIBOOT_HEX}")
target_link_libraries(spoonful-unoboot PRIVATE PkgConfig::SIMAVR ${SPOONFUL_LIBELF} spoonful_host)
add_dependencies(spoonful-unoboot spoonful-optiboot)
# The console carries the image it was built with and flashes it (core/firmwareflasher.h).
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/uno9600/spoonful.ino.hex DESTINATION share/spoonful/firmware
  RENAME spoonful-uno.hex)
