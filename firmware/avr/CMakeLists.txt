# The Uno image as a test: build.sh compiles the sketch folder the way the Arduino IDE does
# (Debian's gcc-avr, avr-libc, arduino-core-avr) and fails when the image is over budget
# (flash 24000 bytes, static SRAM 1400 bytes).
# A machine without the AVR toolchain gets a test that fails and says what to install: the
# image's size is never silently left unchecked.
find_program(SPOONFUL_AVR_GXX avr-g++)
find_program(SPOONFUL_BASH bash REQUIRED)
set(SPOONFUL_ARDUINO_AVR /usr/share/arduino/hardware/arduino/avr CACHE PATH
    "The Arduino AVR core (platform.txt, boards.txt, cores/, variants/)")

set(_avr_missing "")
if(NOT SPOONFUL_AVR_GXX)
  set(_avr_missing "avr-g++ not found")
elseif(NOT EXISTS ${SPOONFUL_ARDUINO_AVR}/platform.txt)
  set(_avr_missing "no Arduino AVR core at ${SPOONFUL_ARDUINO_AVR}")
endif()

if(_avr_missing)
  message(WARNING "firmware_avr_size: ${_avr_missing}; the test will fail. "
    "Install: apt-get install gcc-avr avr-libc arduino-core-avr")
  add_test(NAME firmware_avr_size
    COMMAND ${SPOONFUL_BASH} -c "echo 'firmware_avr_size: ${_avr_missing}: install gcc-avr avr-libc arduino-core-avr' >&2; exit 1")
else()
  add_test(NAME firmware_avr_size
    COMMAND ${SPOONFUL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/build.sh ${CMAKE_CURRENT_BINARY_DIR}/uno
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(firmware_avr_size PROPERTIES
    ENVIRONMENT "ARDUINO_AVR=${SPOONFUL_ARDUINO_AVR}")
  # The stock Arduino IDE compiles with -std=gnu++11: the sketch must build that way too.
  add_test(NAME firmware_avr_gnu11
    COMMAND ${SPOONFUL_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/build.sh ${CMAKE_CURRENT_BINARY_DIR}/uno11
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(firmware_avr_gnu11 PROPERTIES TIMEOUT 300 LABELS "firmware;avr"
    ENVIRONMENT "ARDUINO_AVR=${SPOONFUL_ARDUINO_AVR};SPOONFUL_CXXSTD=gnu++11")
endif()
set_tests_properties(firmware_avr_size PROPERTIES TIMEOUT 300 LABELS "firmware;avr")
