# The `iac` command line: list, keys, show, run, sweep, dot, animate and plot scenarios;
# summarize robots.
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
# Sweeps over MPI ranks when MPI is there (Debian: libopenmpi-dev, openmpi-bin; the install
# script installs them); without it `iac sweep` runs on local threads only.
find_package(MPI COMPONENTS CXX)

# Every source of this folder but the MPI executor (added below when MPI is found).
file(GLOB iac_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM iac_sources ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep_executor.cc)
add_executable(iac ${iac_sources})
target_include_directories(iac PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(iac PRIVATE iac_diagrams CLI11::CLI11 Threads::Threads iac_warnings)
target_precompile_headers(iac PRIVATE ${IAC_PRECOMPILED_HEADERS})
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
  set_tests_properties(iac_cli PROPERTIES TIMEOUT 600 COST 50)  # the longest: start it first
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
iac_test_program(cli_tests WITHOUT_EIGEN)  # it runs the iac program only
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
