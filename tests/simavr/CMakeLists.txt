# The console's core against the real Uno firmware: spoonful-avrsim runs the AVR image in
# simavr and the tests talk to it through a real QSerialPort on its pseudo-terminal. Without
# simavr or the AVR toolchain the tests are still registered, and fail saying what to install;
# with SPOONFUL_AVR=OFF (no Uno image wanted) there are none, as for firmware/avr.
set(_avrsim_tests tst_avrsim_link tst_avrsim_cycle tst_avrsim_faults tst_avrsim_burst
  tst_avrsim_safety_guard tst_avrsim_safety_mouth tst_avrsim_safety_input
  tst_avrsim_lock tst_avrsim_lock_idle tst_avrsim_voice tst_avrsim_inputs tst_avrsim_inputs_stop
  tst_avrsim_inputs_face tst_avrsim_inputs_nod tst_avrsim_inputs_scan)

if(NOT SPOONFUL_AVR)
  return()
endif()
if(NOT TARGET spoonful-avrsim)
  set(_why "${SPOONFUL_AVRSIM_MISSING}")
  if(NOT _why)
    set(_why "spoonful-avrsim is not built")
  endif()
  foreach(name ${_avrsim_tests})
    add_test(NAME ${name} COMMAND sh -c "echo '${name}: ${_why}' >&2; exit 1")
    set_tests_properties(${name} PROPERTIES LABELS "simavr")
  endforeach()
  return()
endif()

foreach(name ${_avrsim_tests})
  spoonful_add_test(NAME ${name}
    SOURCES ${name}.cpp avrsim_fixture.cpp avrsim_process.cpp
    LIBS spoonful_core
    TIMEOUT 240)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/firmware/host)
  set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT "SPOONFUL_AVRSIM=$<TARGET_FILE:spoonful-avrsim>")
  set_property(TEST ${name} APPEND PROPERTY LABELS "simavr")
  # libsimavr leaves its allocations alive at exit; every other check stays on.
  if(SPOONFUL_SANITIZE)
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
  add_dependencies(${name} spoonful-avrsim)
endforeach()
# Eleven minutes of the chip's clock, run through (the harness cannot move it on): about 2 min
# of wall time on an idle machine, up to 10 on a busy one. It runs with the Uno image's own
# tests (label avr: the plain build's stage of dev.sh test), not again in the sanitized stage,
# where the simulator's ASan build would take several times longer for no other check.
set_tests_properties(tst_avrsim_lock_idle PROPERTIES TIMEOUT 1600)
set_property(TEST tst_avrsim_lock_idle APPEND PROPERTY LABELS "avr")

# The console's flasher with Debian's avrdude into an Uno with optiboot (spoonful-unoboot) on a
# pty: write, verify, the chip's flash against the .hex, the flashed image's $V.
find_program(SPOONFUL_AVRDUDE avrdude)
if(NOT SPOONFUL_AVRDUDE)
  add_test(NAME tst_flash_unoboot COMMAND sh -c "echo 'tst_flash_unoboot: avrdude not found: apt-get install avrdude' >&2; exit 1")
else()
  spoonful_add_test(NAME tst_flash_unoboot SOURCES tst_flash_unoboot.cpp LIBS spoonful_core TIMEOUT 400)
  set_property(TEST tst_flash_unoboot APPEND PROPERTY ENVIRONMENT
    "SPOONFUL_UNOBOOT=$<TARGET_FILE:spoonful-unoboot>"
    "SPOONFUL_FIRMWARE_HEX=${CMAKE_BINARY_DIR}/firmware/simavr/uno9600/spoonful.ino.hex")
  if(SPOONFUL_SANITIZE)
    set_property(TEST tst_flash_unoboot APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
  add_dependencies(tst_flash_unoboot spoonful-unoboot spoonful-avrsim-images)
endif()
set_property(TEST tst_flash_unoboot APPEND PROPERTY LABELS "simavr")
