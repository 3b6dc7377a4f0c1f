# The console installs like a desktop program (packaging/): `cmake --install` into a scratch
# root puts every program, the .desktop entry, the AppStream metainfo and the icon where a
# desktop looks for them, both files validate, and CPack's .deb declares what it needs.
# Label "install": it needs the installed programs built, so ./dev.sh test runs it in the
# plain build (the programs as shipped).
find_program(SPOONFUL_APPSTREAMCLI appstreamcli)
find_program(SPOONFUL_DESKTOP_VALIDATE desktop-file-validate)
add_test(NAME install_layout
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${CMAKE_BINARY_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/root)
set_tests_properties(install_layout PROPERTIES LABELS install TIMEOUT 300
  ENVIRONMENT "APPSTREAMCLI=${SPOONFUL_APPSTREAMCLI};DESKTOP_VALIDATE=${SPOONFUL_DESKTOP_VALIDATE}")
