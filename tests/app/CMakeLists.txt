# The console's widgets, driven through QTest (clicks and keys) against the simulated robot,
# offscreen. One program per panel; tst_mainwindow runs the issue's end-to-end flows.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets) # imported targets are per directory
spoonful_add_test(NAME tst_mainwindow SOURCES tst_mainwindow.cpp
  LIBS spoonful_app Qt6::Widgets TIMEOUT 240)
# Every view at 1280 x 800 with the text at 100, 115 and 125 %, and View > Text size.
spoonful_add_test(NAME tst_fitscreen SOURCES tst_fitscreen.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 240)
spoonful_add_test(NAME tst_connectpanel
  SOURCES tst_connectpanel.cpp ${CMAKE_SOURCE_DIR}/tests/sim/sim_process.cpp
  LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
target_include_directories(tst_connectpanel PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
add_dependencies(tst_connectpanel spoonful-sim)
# spoonful-console --help and a wrong option with no display at all.
spoonful_add_test(NAME tst_consoleoptions SOURCES tst_consoleoptions.cpp TIMEOUT 120)
target_compile_definitions(tst_consoleoptions PRIVATE SPOONFUL_CONSOLE="$<TARGET_FILE:spoonful-console>")
add_dependencies(tst_consoleoptions spoonful-console)
spoonful_add_test(NAME tst_livepanel SOURCES tst_livepanel.cpp LIBS spoonful_app Qt6::Widgets)
# A Live plot saved as CSV and PNG; the Traffic view decoding status lines and saving to a file.
spoonful_add_test(NAME tst_keeping SOURCES tst_keeping.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
# The Live panel's input events, and each mode tried from its controls on the simulated robot.
spoonful_add_test(NAME tst_inputevents SOURCES tst_inputevents.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 300)
# The Rehearse box: the person and the faults played on the simulated robot, and what the firmware does.
spoonful_add_test(NAME tst_rehearse SOURCES tst_rehearse.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 300)
# The Bluetooth search's messages as Words, said again after a language switch.
spoonful_add_test(NAME tst_bluetoothscan SOURCES tst_bluetoothscan.cpp LIBS spoonful_app Qt6::Widgets)
spoonful_add_test(NAME tst_teachpanel SOURCES tst_teachpanel.cpp LIBS spoonful_app Qt6::Widgets)
# The try speed put back until it holds, and "Keep on the robot" asking while it has not.
spoonful_add_test(NAME tst_slowtry SOURCES tst_slowtry.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 180)
# Messages already shown in the Teach and Settings panels and the status bar follow a language switch.
spoonful_add_test(NAME tst_language SOURCES tst_language.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
# Values in the caregiver's units (the difference table), one unit of length for the whole console.
spoonful_add_test(NAME tst_units SOURCES tst_units.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
# The Live tab's CPU with the robot idle, printed (docs/figures.md); two 30 s measurements.
spoonful_add_test(NAME tst_livecpu SOURCES tst_livecpu.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 180)
spoonful_add_test(NAME tst_settingspanel SOURCES tst_settingspanel.cpp LIBS spoonful_app Qt6::Widgets)
spoonful_add_test(NAME tst_voicepanel SOURCES tst_voicepanel.cpp LIBS spoonful_app Qt6::Widgets)
# The whole console in Spanish: no English sentence from core on screen.
spoonful_add_test(NAME tst_spanish SOURCES tst_spanish.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
target_compile_definitions(tst_spanish PRIVATE
  SPOONFUL_TS_ES="${CMAKE_SOURCE_DIR}/translations/spoonful_es.ts")
spoonful_add_test(NAME tst_panelparts SOURCES tst_panelparts.cpp LIBS spoonful_app Qt6::Widgets)
# The setup lock's box: lock state, set a code, unlock, remembered only when asked.
spoonful_add_test(NAME tst_unlockbox SOURCES tst_unlockbox.cpp LIBS spoonful_app Qt6::Widgets)
# Pairing from the Bluetooth box through the console's agent, against a mock BlueZ.
spoonful_add_test(NAME tst_pairing SOURCES tst_pairing.cpp LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
# The factory-PIN warning, the state at a glance, the cycle's steps, the first-run checklist.
spoonful_add_test(NAME tst_firstsight
  SOURCES tst_firstsight.cpp ${CMAKE_SOURCE_DIR}/tests/sim/sim_process.cpp
  LIBS spoonful_app Qt6::Widgets TIMEOUT 240)
target_include_directories(tst_firstsight PRIVATE ${CMAKE_SOURCE_DIR}/tests/sim)
add_dependencies(tst_firstsight spoonful-sim)
# Discovery, pairing and the remembered robot through Qt's own BlueZ backend, against the mock.
spoonful_add_test(NAME tst_bluezdiscovery SOURCES tst_bluezdiscovery.cpp LIBS spoonful_app Qt6::Widgets
  TIMEOUT 180)
# The HC-06 set-up box through a pty against the model of the module.
spoonful_add_test(NAME tst_modulesetup SOURCES tst_modulesetup.cpp
  ${CMAKE_SOURCE_DIR}/tests/links/ptypair.cpp ${CMAKE_SOURCE_DIR}/tests/support/hc06model.h
  LIBS spoonful_app Qt6::Widgets TIMEOUT 120)
target_include_directories(tst_modulesetup PRIVATE ${CMAKE_SOURCE_DIR}/tests/links)
# The firmware box: the older-firmware offer against the simulated robot, the flash steps with
# real avrdude, and (with simavr) a flash into optiboot through a pty.
spoonful_add_test(NAME tst_firmwarebox SOURCES tst_firmwarebox.cpp LIBS spoonful_app Qt6::Widgets
  TIMEOUT 400)
set_property(TEST tst_firmwarebox APPEND PROPERTY ENVIRONMENT
  "SPOONFUL_FIRMWARE_HEX=${CMAKE_BINARY_DIR}/firmware/simavr/uno9600/spoonful.ino.hex")
if(TARGET spoonful-unoboot)
  set_property(TEST tst_firmwarebox APPEND PROPERTY ENVIRONMENT "SPOONFUL_UNOBOOT=$<TARGET_FILE:spoonful-unoboot>")
  add_dependencies(tst_firmwarebox spoonful-unoboot)
  if(SPOONFUL_SANITIZE)
    # spoonful-unoboot leaves simavr's core allocated when avrdude is done with it (as
    # tst_flash_unoboot notes); leaks are not looked for in this test's processes.
    set_property(TEST tst_firmwarebox APPEND PROPERTY ENVIRONMENT_MODIFICATION
      "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endif()
