# The host side of the seam: the simulated Uno and world (tests use it directly) and
# spoonful-sim, which puts it on a pseudo-terminal or stdin/stdout.
add_library(spoonful_host STATIC
  sim_robot.cpp
  sim_zx.cpp
  zx_model.cpp
  sim_options.cpp
  sim_person.cpp
)
target_include_directories(spoonful_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(spoonful_host PUBLIC spoonful_firmware)
target_compile_options(spoonful_host PRIVATE -Wall -Wextra)

add_executable(spoonful-sim sim_main.cpp pty.cpp)
target_link_libraries(spoonful-sim PRIVATE spoonful_host util)
install(TARGETS spoonful-sim RUNTIME DESTINATION bin)

# Figures of the firmware on the simulated robot (docs/figures.md); run by CTest too.
add_executable(spoonful-bench bench_main.cpp)
target_link_libraries(spoonful-bench PRIVATE spoonful_host)
add_test(NAME bench_firmware COMMAND ${SPOONFUL_TEST_LAUNCHER} $<TARGET_FILE:spoonful-bench> 100)
# Labelled so that CI takes its figures from the plain build only (see dev.sh).
set_tests_properties(bench_firmware PROPERTIES LABELS "bench")
spoonful_sanitized_test(bench_firmware)
