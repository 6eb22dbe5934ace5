include(GoogleTest)

# One test executable per folder of tests/, one test file per class or block. COST orders
# the tests on a machine with no timings of an earlier run (a fresh CI): ctest -j starts
# the higher costs first, so the long experiment tests do not end up running alone.
function(iac_test_folder name folder cost)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  foreach(library ${ARGN})
    if(NOT TARGET ${library})
      return()
    endif()
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock iac_warnings)
  target_compile_definitions(${name} PRIVATE IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 COST ${cost})
endfunction()

iac_test_folder(framework_tests framework 0 iac_framework)
iac_test_folder(plant_tests plant 1 iac_plant)
iac_test_folder(blocks_tests blocks 1 iac_blocks)
iac_test_folder(diagrams_tests diagrams 5 iac_diagrams)
add_subdirectory(browser)
add_subdirectory(fuzz)
