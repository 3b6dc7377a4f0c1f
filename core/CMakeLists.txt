# The console's core (Qt, no widgets). For now it holds the pieces the firmware shares with
# the console, compiled from the sketch folder: the wire protocol and the voice matcher.
add_library(spoonful_core STATIC
  ${CMAKE_SOURCE_DIR}/firmware/spoonful/src/protocol.cpp
  ${CMAKE_SOURCE_DIR}/firmware/spoonful/src/voice.cpp
)
target_include_directories(spoonful_core PUBLIC ${CMAKE_SOURCE_DIR}/firmware/spoonful/src)
target_link_libraries(spoonful_core PUBLIC Qt6::Core)
