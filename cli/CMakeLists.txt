# The `iac` command line: list, keys, show, run, sweep, dot, animate and plot scenarios;
# summarize robots.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
# Sweeps over MPI ranks when MPI is there (Debian: libopenmpi-dev, openmpi-bin; the install
# script installs them); without it `iac sweep` runs on local threads only.
find_package(MPI COMPONENTS CXX)

add_executable(iac iac.cc scenario_arguments.cc run_command.cc signal_guard.cc sweep_command.cc
                   sweep_progress.cc gnuplot.cc plot_command.cc sweep_plot.cc robot_command.cc
                   animate_command.cc)
target_include_directories(iac PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(iac PRIVATE iac_diagrams CLI11::CLI11 Threads::Threads iac_warnings)
if(MPI_CXX_FOUND)
  target_sources(iac PRIVATE mpi_sweep_executor.cc)
  target_link_libraries(iac PRIVATE MPI::MPI_CXX)
  # IAC_WITH_MPI compiles the MPI sweep in; the C API only (no deprecated C++ bindings).
  target_compile_definitions(iac PRIVATE IAC_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  message(STATUS "iac sweep: MPI ${MPI_CXX_VERSION} found, mpirun spreads sweeps over ranks")
else()
  message(STATUS "iac sweep: no MPI, sweeps run on local threads only")
endif()
# `iac plot` finds its gnuplot scripts in $IAC_PLOT_DIR, else <exe>/../share/iac/plot (the
# installed copy), else this source tree's scripts/plot.
target_compile_definitions(iac PRIVATE IAC_PLOT_DIR="${PROJECT_SOURCE_DIR}/scripts/plot")

# End to end: list, keys, a 0.5 s fig2 run, an unknown --set key, sweeps (threads and, when
# built with MPI, ranks), dot, plot.
find_program(IAC_DOT_PROGRAM dot)
find_program(IAC_GNUPLOT_PROGRAM gnuplot)
if(IAC_DOT_PROGRAM AND IAC_GNUPLOT_PROGRAM)
  add_test(NAME iac_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:iac>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
  set_tests_properties(iac_cli PROPERTIES TIMEOUT 600)
else()
  message(STATUS "iac_cli test skipped: needs graphviz (dot) and gnuplot")
endif()
