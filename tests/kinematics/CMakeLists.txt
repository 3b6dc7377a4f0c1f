# Kinematics of the console's core: forward kinematics by hand, calibration, IK round trips,
# Cartesian jogs, path checks, and agreement with the firmware's own planar check, whose
# sources (kinematics.cpp, settings.cpp and the protocol.cpp it needs) are compiled in here.
set(FW_SRC ${CMAKE_SOURCE_DIR}/firmware/spoonful/src)
spoonful_add_test(NAME tst_kinematics
  SOURCES tst_kinematics.cpp ${FW_SRC}/kinematics.cpp ${FW_SRC}/settings.cpp ${FW_SRC}/protocol.cpp
  LIBS spoonful_core)
# The firmware's headers are reached as spoonful/src/... (as the firmware's own tests do).
target_include_directories(tst_kinematics PRIVATE ${CMAKE_SOURCE_DIR}/firmware)
