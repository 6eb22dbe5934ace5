# The `iac` command line: list, keys, show, run, dot and plot scenarios; summarize robots.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_executable(iac iac.cc scenario_arguments.cc run_command.cc plot_command.cc robot_command.cc)
target_include_directories(iac PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(iac PRIVATE iac_diagrams CLI11::CLI11 Threads::Threads iac_warnings)
# `iac plot` finds its gnuplot scripts in $IAC_PLOT_DIR, else <exe>/../share/iac/plot (the
# installed copy), else this source tree's scripts/plot.
target_compile_definitions(iac PRIVATE IAC_PLOT_DIR="${PROJECT_SOURCE_DIR}/scripts/plot")

# End to end: list, keys, a 0.5 s fig2 run, an unknown --set key, dot, plot.
find_program(IAC_DOT_PROGRAM dot)
find_program(IAC_GNUPLOT_PROGRAM gnuplot)
if(IAC_DOT_PROGRAM AND IAC_GNUPLOT_PROGRAM)
  add_test(NAME iac_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:iac>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
  set_tests_properties(iac_cli PROPERTIES TIMEOUT 300)
else()
  message(STATUS "iac_cli test skipped: needs graphviz (dot) and gnuplot")
endif()

# The program's tests in C++ (tests/cli/): tables of malformed URDF files, scenario files and
# --set values (each exits 2 naming the file, position and field); runs that give the same
# files twice; interrupted and killed runs that leave no incomplete file under a final name.
file(GLOB cli_test_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/*.cc)
add_executable(cli_tests ${cli_test_sources})
target_link_libraries(cli_tests PRIVATE GTest::gtest_main GTest::gmock iac_warnings)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE IAC_PROGRAM="$<TARGET_FILE:iac>"
                                            IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests iac)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
