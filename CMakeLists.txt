# Spoonful: firmware logic (portable C++14), its host seam and simulator, the console's core
# and app (Qt 6.4+), and the tests. The AVR build of the sketch is a test of its own
# (firmware/avr), so `ctest` proves the Uno image still fits.
cmake_minimum_required(VERSION 3.22)
project(Spoonful VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SPOONFUL_TESTS "Build the tests" ON)
option(SPOONFUL_AVR "Build the Uno image with avr-gcc as a test" ON)

option(SPOONFUL_SANITIZE "Build every host program with AddressSanitizer and UBSan" OFF)
set(SPOONFUL_SANITIZE_TIMEOUT_FACTOR 4 CACHE STRING
    "Sanitized builds multiply every test's TIMEOUT by this")

find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort Test)

# The sanitized build: every host target instrumented, the first undefined behaviour fatal.
# The Uno image is built by avr-gcc in firmware/avr/build.sh and is not touched. Configure it
# with clang-14 (./dev.sh test does): clang's AddressSanitizer and UBSan share one runtime, so
# both honour log_path and tests/sanitized.sh gets the reports of the programs a test starts;
# gcc's UBSan, linked beside its ASan, always writes to the program's own stderr, which a test
# may never read. clang is also the fuzz targets' compiler.
if(SPOONFUL_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "SPOONFUL_SANITIZE needs clang or gcc, not ${CMAKE_CXX_COMPILER_ID}")
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(WARNING "SPOONFUL_SANITIZE with gcc: UBSan reports of the programs a test starts "
      "go to their stderr only; configure with clang-14 to have them collected")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Sanitized tests start through tests/sanitized.sh, which collects the reports of the test and
# of every program it starts (spoonful-sim, -avrsim, -cli), prints them and fails the test on
# any: add_test(NAME n COMMAND ${SPOONFUL_TEST_LAUNCHER} $<TARGET_FILE:prog> ...), then
# spoonful_sanitized_test(n) for the options and the longer timeout. Both are no-ops when plain.
set(SPOONFUL_TEST_LAUNCHER "")
if(SPOONFUL_SANITIZE)
  find_program(SPOONFUL_SANITIZE_BASH bash REQUIRED)
  set(SPOONFUL_TEST_LAUNCHER ${SPOONFUL_SANITIZE_BASH} ${CMAKE_SOURCE_DIR}/tests/sanitized.sh)
endif()
function(spoonful_sanitized_test)
  if(NOT SPOONFUL_SANITIZE)
    return()
  endif()
  foreach(name ${ARGN})
    get_test_property(${name} TIMEOUT t)
    if(NOT t)
      set(t 1500) # CTest's default
    endif()
    math(EXPR t "${t} * ${SPOONFUL_SANITIZE_TIMEOUT_FACTOR}")
    set_tests_properties(${name} PROPERTIES TIMEOUT ${t})
    # A separate property from ENVIRONMENT, so a directory that sets its own still gets these.
    set_property(TEST ${name} APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "ASAN_OPTIONS=set:halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1"
      "UBSAN_OPTIONS=set:halt_on_error=1:print_stacktrace=1")
    set_property(TEST ${name} APPEND PROPERTY LABELS "sanitized")
  endforeach()
endfunction()

if(SPOONFUL_TESTS)
  enable_testing()
endif()
add_subdirectory(firmware)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(app)
add_subdirectory(packaging)
if(SPOONFUL_TESTS)
  add_subdirectory(tests)
endif()
