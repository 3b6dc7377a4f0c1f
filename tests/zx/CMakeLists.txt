# The ZX sensor driver against the register-level simulated sensor, on a test bus with a
# virtual clock. Only the two sources under test are compiled in: the rest of the firmware
# library is not needed and may be half-written.
spoonful_add_test(NAME tst_zx
  SOURCES tst_zx.cpp
          ${CMAKE_SOURCE_DIR}/firmware/spoonful/src/zx.cpp
          ${CMAKE_SOURCE_DIR}/firmware/host/sim_zx.cpp
          ${CMAKE_SOURCE_DIR}/firmware/host/zx_model.cpp)
target_include_directories(tst_zx PRIVATE
  ${CMAKE_SOURCE_DIR}/firmware/spoonful/src
  ${CMAKE_SOURCE_DIR}/firmware/host)
target_compile_options(tst_zx PRIVATE -Wall -Wextra)
