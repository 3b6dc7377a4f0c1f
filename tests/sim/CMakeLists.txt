# spoonful-sim end to end: a real QSerialPort on the simulator's pseudo-terminal.
spoonful_add_test(NAME tst_sim_pty
  SOURCES tst_sim_pty.cpp line_client.cpp sim_process.cpp
  LIBS Qt6::SerialPort spoonful_firmware
  TIMEOUT 120)
# The test starts the simulator binary: build it first.
add_dependencies(tst_sim_pty spoonful-sim)
