# packaging/ - what makes the console install like a desktop program: the .desktop entry, the
# AppStream metainfo and the icon in their standard places (GNUInstallDirs), and a Debian
# package by CPack (`cpack -G DEB` in a build directory) whose library dependencies
# dpkg-shlibdeps works out from the programs themselves.
include(GNUInstallDirs)

set(SPOONFUL_APP_ID org.spoonful.Console)
install(FILES ${SPOONFUL_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${SPOONFUL_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${CMAKE_SOURCE_DIR}/resources/spoonful.png
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/64x64/apps RENAME ${SPOONFUL_APP_ID}.png)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs/protocol.md
  DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/spoonful)

set(CPACK_PACKAGE_NAME spoonful)
set(CPACK_PACKAGE_VENDOR "Spoonful")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Caregiver's console and simulators for the Spoonful feeding robot")
set(CPACK_PACKAGE_DESCRIPTION
  "The console pairs with the robot's HC-06 over Bluetooth (or USB serial), shows the ZX sensor\n and the joints live, teaches bowl and mouth poses and sets the robot up. spoonful-cli does the\n same from a terminal; spoonful-sim and spoonful-avrsim run the robot's firmware without one.")
set(CPACK_PACKAGE_CONTACT "Spoonful makers <makers@spoonful.invalid>")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so dpkg-shlibdeps cannot see them: the platform plugins every Qt window
# needs, and the BlueZ daemon the Bluetooth link talks to. avrdude flashes the Uno.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bluez, avrdude")
include(CPack)
