# The voice-text matcher, compiled from the sketch folder on its own: it needs nothing else
# from the firmware, so the rest of the library may be half-written while it is tested.
spoonful_add_test(NAME tst_voice
  SOURCES tst_voice.cpp
          ${CMAKE_SOURCE_DIR}/firmware/spoonful/src/voice.cpp
  TIMEOUT 60)
target_include_directories(tst_voice PRIVATE ${CMAKE_SOURCE_DIR}/firmware/spoonful/src)
target_compile_options(tst_voice PRIVATE -Wall -Wextra)
