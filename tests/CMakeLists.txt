include(GoogleTest)

# One test executable per folder of tests/, one test file per class or block.
function(iac_test_folder name folder)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock iac_warnings)
  target_compile_definitions(${name} PRIVATE IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

iac_test_folder(framework_tests framework iac_framework)
iac_test_folder(plant_tests plant iac_plant)
iac_test_folder(blocks_tests blocks iac_blocks)
iac_test_folder(diagrams_tests diagrams iac_diagrams)
