# The console's links: serial port (on real pseudo-terminals), Bluetooth (the real backend on
# this machine, a fake one for the rest), the in-process simulated robot, the reconnector.
spoonful_add_test(NAME tst_seriallink SOURCES tst_seriallink.cpp ptypair.h ptypair.cpp
  LIBS spoonful_core TIMEOUT 60)
spoonful_add_test(NAME tst_bluetoothlink SOURCES tst_bluetoothlink.cpp fakebluetooth.h
  LIBS spoonful_core TIMEOUT 60)
spoonful_add_test(NAME tst_simlink SOURCES tst_simlink.cpp LIBS spoonful_core TIMEOUT 60)
spoonful_add_test(NAME tst_reconnector SOURCES tst_reconnector.cpp ptypair.h ptypair.cpp
  LIBS spoonful_core TIMEOUT 60)
# Pairing through the console's own BlueZ agent, against python-dbusmock's BlueZ on a private
# D-Bus daemon (Debian: python3-dbusmock, dbus-daemon).
spoonful_add_test(NAME tst_bluezpairing SOURCES tst_bluezpairing.cpp LIBS spoonful_core TIMEOUT 120)
# Setting up the HC-06 (both AT dialects) through SerialLink on a pty, against a model of it.
spoonful_add_test(NAME tst_hc06setup SOURCES tst_hc06setup.cpp ptypair.h ptypair.cpp
  ${CMAKE_SOURCE_DIR}/tests/support/hc06model.h
  LIBS spoonful_core TIMEOUT 240)
# The one link factory: each kind of config builds its link (a real pty for the serial one),
# bad configs are refused with a reason, the last robot goes through QSettings.
spoonful_add_test(NAME tst_linkconfig SOURCES tst_linkconfig.cpp ptypair.h ptypair.cpp
  LIBS spoonful_core TIMEOUT 60)
target_include_directories(tst_hc06setup PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
