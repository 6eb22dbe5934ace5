# The `iac` command line: list, keys, show, run, dot, animate and plot scenarios; summarize robots.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)

add_executable(iac iac.cc scenario_arguments.cc run_command.cc plot_command.cc robot_command.cc
                   animate_command.cc)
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
