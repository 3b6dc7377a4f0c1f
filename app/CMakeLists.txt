# The caregiver console (Qt Widgets): views and user flow only; everything it shows comes from
# spoonful_core. Translations live in translations/ and are embedded under :/i18n.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts LinguistTools)

set(APP_SOURCES
  main.cpp
  mainwindow.h mainwindow.cpp
  textsize.h textsize.cpp
  connectpanel.h connectpanel.cpp
  connectionstatusbox.h connectionstatusbox.cpp
  simulatedrobotbox.h simulatedrobotbox.cpp
  serialportbox.h serialportbox.cpp
  bluetoothbox.h bluetoothbox.cpp
  modulesetupbox.h modulesetupbox.cpp
  stopbar.h stopbar.cpp
  unlockbox.h unlockbox.cpp
  trafficview.h trafficview.cpp
  stopkeys.h stopkeys.cpp
  language.h language.cpp
  bluetoothscan.h bluetoothscan.cpp
  screenshots.h screenshots.cpp
  livepanel.h livepanel_p.h livepanel.cpp livepanel_layout.cpp
  livereadouts.h livereadouts.cpp
  inputeventsview.h inputeventsview.cpp inputtrybox.h inputtrybox.cpp
  rehearsebox.h rehearsebox.cpp
  armview.h armview.cpp
  armdrawing.h armdrawing.cpp
  traceplot.h traceplot.cpp plotexport.h plotexport.cpp
  traceplotdrawing.h traceplotdrawing.cpp
  teachpanel.h teachpanel.cpp panelcolumns.h
  jointjogbox.h jointjogbox.cpp
  spoonjogbox.h spoonjogbox.cpp
  posesavebox.h posesavebox.cpp
  foodnamesbox.h foodnamesbox.cpp
  trybox.h trybox.cpp
  foodnamefields.h foodnamefields.cpp
  settingspanel.h settingspanel.cpp
  differencebanner.h differencebanner.cpp
  profilebox.h profilebox.cpp
  settinggroupbox.h settinggroupbox.cpp
  firmwarebox.h firmwarebox.cpp
  voicepanel.h voicepanel.cpp
  speechbox.h speechbox.cpp
  jogrepeater.h jogrepeater.cpp
  slowtry.h slowtry.cpp
  words.h messagelabel.h messagelabel.cpp
  robotstate.h robotstate.cpp
  firstrunchecklist.h firstrunchecklist.cpp
  foodnamevalidator.h
)
# Everything but main.cpp goes into a library, so GUI tests drive the very widgets the app shows.
list(FILTER APP_SOURCES EXCLUDE REGEX "main\\.cpp$")
add_library(spoonful_app STATIC ${APP_SOURCES})
set_target_properties(spoonful_app PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(spoonful_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spoonful_app PUBLIC spoonful_core Qt6::Widgets Qt6::Charts)

# Spanish and French, embedded under :/i18n as spoonful_<lang>.qm. lupdate reads the app's
# sources and all of core's: core's messages reach the views as they are (the links', the
# robot's refusals and events in words, path checks, profiles, pairing and module set-up).
# `cmake --build B --target update_translations` refreshes the .ts files.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/*.cpp)
qt_add_translations(spoonful_app
  TS_FILES
    ${CMAKE_SOURCE_DIR}/translations/spoonful_es.ts
    ${CMAKE_SOURCE_DIR}/translations/spoonful_fr.ts
  SOURCES
    ${APP_SOURCES}
    ${CORE_SOURCES}
  LUPDATE_OPTIONS -no-obsolete)

add_executable(spoonful-console main.cpp)
target_link_libraries(spoonful-console PRIVATE spoonful_app)
qt_add_resources(spoonful-console "icons" PREFIX "/" BASE ${CMAKE_SOURCE_DIR}/resources
  FILES ${CMAKE_SOURCE_DIR}/resources/spoonful.png)
install(TARGETS spoonful-console RUNTIME DESTINATION bin)
