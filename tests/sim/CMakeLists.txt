# spoonful-sim end to end over a real QSerialPort on its pseudo-terminal (the protocol, and
# the program around it), and the scripted person it puts in front of the ZX sensor.
foreach(name tst_sim_protocol tst_sim_process)
  spoonful_add_test(NAME ${name}
    SOURCES ${name}.cpp sim_fixture.cpp line_client.cpp sim_process.cpp
    LIBS Qt6::SerialPort spoonful_firmware
    TIMEOUT 120)
  # The tests start the simulator binary: build it first.
  add_dependencies(${name} spoonful-sim)
endforeach()

spoonful_add_test(NAME tst_sim_person
  SOURCES tst_sim_person.cpp
  LIBS spoonful_host)
