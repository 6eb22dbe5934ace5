include(GoogleTest)

# One test executable per folder of tests/, one test file per class or block. COST orders
# the tests on a machine with no timings of an earlier run (a fresh CI): ctest -j starts
# the higher costs first, so the long experiment tests do not end up running alone.
# ONE_PROCESS_SUITES: suites that are one ctest test each (all their tests in one process)
# instead of one per test: their tests share runs of whole experiments through a static
# cache (each experiment is simulated once per process), so one process simulates each
# experiment once where a process per test would simulate it again for every test that
# reads it. Their tests' own names and results are in the suite's output.
function(iac_test_folder name folder cost)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "ONE_PROCESS_SUITES")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  foreach(library ${arg_UNPARSED_ARGUMENTS})
    if(NOT TARGET ${library})
      return()
    endif()
  endforeach()
  add_executable(${name} ${sources})
  # In a unity build a test program is batched by subfolder (tests/plant/mujoco/, ...): a
  # batch is one concern's tests, whose helpers in anonymous namespaces are named apart.
  foreach(source IN LISTS sources)
    get_filename_component(group ${source} DIRECTORY)
    file(RELATIVE_PATH group ${CMAKE_CURRENT_SOURCE_DIR} ${group})
    string(REPLACE "/" "_" group ${group})
    set_source_files_properties(${source} PROPERTIES UNITY_GROUP ${group})
  endforeach()
  set_target_properties(${name} PROPERTIES UNITY_BUILD_MODE GROUP)
  target_link_libraries(${name} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest_main GTest::gmock
                                        iac_warnings)
  target_compile_definitions(${name} PRIVATE IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  iac_test_program(${name})
  set(filter "*")
  if(arg_ONE_PROCESS_SUITES)
    list(TRANSFORM arg_ONE_PROCESS_SUITES APPEND ".*" OUTPUT_VARIABLE patterns)
    list(JOIN patterns ":" excluded)
    set(filter "-${excluded}")
  endif()
  gtest_discover_tests(${name} TEST_FILTER "${filter}" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 COST ${cost})
  foreach(suite IN LISTS arg_ONE_PROCESS_SUITES)
    add_test(NAME ${suite}.all COMMAND ${name} --gtest_filter=${suite}.*)
    # A suite renamed or gone would otherwise pass, running nothing.
    set_tests_properties(${suite}.all PROPERTIES TIMEOUT 1200 COST 100
                                                 FAIL_REGULAR_EXPRESSION "Running 0 tests")
  endforeach()
endfunction()

iac_test_folder(framework_tests framework 0 iac_framework)
iac_test_folder(plant_tests plant 1 iac_plant)
iac_test_folder(blocks_tests blocks 1 iac_blocks)
iac_test_folder(diagrams_tests diagrams 5 iac_diagrams
                ONE_PROCESS_SUITES SpatialExperiments ExperimentRunnerTest)
add_subdirectory(browser)
add_subdirectory(fuzz)

# The docs name only paths that exist (scripts/check-doc-paths.py), and the check catches a
# page that names a file the tree does not have.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(doc_paths_check ${PROJECT_SOURCE_DIR}/scripts/check-doc-paths.py)
  add_test(NAME doc_paths COMMAND ${Python3_EXECUTABLE} ${doc_paths_check} ${PROJECT_SOURCE_DIR})
  set(stale ${CMAKE_CURRENT_BINARY_DIR}/doc_paths_stale)
  file(MAKE_DIRECTORY ${stale}/plant)
  file(WRITE ${stale}/README.md "The plant is in plant/free_floating_plant.h.\n")
  add_test(NAME doc_paths_finds_a_stale_path
           COMMAND ${Python3_EXECUTABLE} ${doc_paths_check} ${stale})
  set_tests_properties(doc_paths_finds_a_stale_path PROPERTIES
                       PASS_REGULAR_EXPRESSION "README.md:1: names plant/free_floating_plant.h")
endif()

# The libraries' includes keep the layers of docs/design.md and have no cycle
# (scripts/check-includes.py), and the check catches an include that points up a layer and a
# cycle, in a small tree of its own.
if(Python3_Interpreter_FOUND)
  set(include_check ${PROJECT_SOURCE_DIR}/scripts/check-includes.py)
  add_test(NAME include_layers COMMAND ${Python3_EXECUTABLE} ${include_check} ${PROJECT_SOURCE_DIR})
  set(bad ${CMAKE_CURRENT_BINARY_DIR}/include_layers_bad)
  file(WRITE ${bad}/plant/model/robot.h "#include \"blocks/control/law.h\"\n")
  file(WRITE ${bad}/blocks/control/law.h "#include \"plant/model/robot.h\"\n")
  file(WRITE ${bad}/diagrams/sweep/plan.h "#include \"diagrams/animation/page.h\"\n")
  file(WRITE ${bad}/diagrams/animation/page.h "\n")
  add_test(NAME include_layers_finds_an_upward_include COMMAND ${Python3_EXECUTABLE} ${include_check} ${bad})
  set_tests_properties(include_layers_finds_an_upward_include PROPERTIES PASS_REGULAR_EXPRESSION
    "plant/model/robot.h:1: includes blocks/control/law.h, a layer above")
  add_test(NAME include_layers_finds_a_cycle COMMAND ${Python3_EXECUTABLE} ${include_check} ${bad})
  set_tests_properties(include_layers_finds_a_cycle PROPERTIES PASS_REGULAR_EXPRESSION
    "include cycle: plant/model/robot.h -> blocks/control/law.h -> plant/model/robot.h")
  add_test(NAME include_layers_finds_a_sibling COMMAND ${Python3_EXECUTABLE} ${include_check} ${bad})
  set_tests_properties(include_layers_finds_a_sibling PROPERTIES PASS_REGULAR_EXPRESSION
    "diagrams/sweep may not include its sibling diagrams/animation")
endif()
