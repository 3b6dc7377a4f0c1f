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

find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort Test)

if(SPOONFUL_TESTS)
  enable_testing()
endif()
add_subdirectory(firmware)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(app)
if(SPOONFUL_TESTS)
  add_subdirectory(tests)
endif()
