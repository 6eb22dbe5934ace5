# examples/: programs a user copies. custom_diagram builds here against the build tree and,
# in the example_find_package test, standalone against an installed iac (consumer/).
add_executable(custom_diagram custom_diagram.cc)
target_link_libraries(custom_diagram PRIVATE iac_blocks iac_plant iac_framework iac_warnings)
add_test(NAME example_custom_diagram
         COMMAND custom_diagram ${CMAKE_CURRENT_BINARY_DIR}/custom_diagram.dot
                 ${CMAKE_CURRENT_BINARY_DIR}/custom_diagram.csv)
set_tests_properties(example_custom_diagram PROPERTIES
  TIMEOUT 300 PASS_REGULAR_EXPRESSION "rms error .* block graph in")

# Installs this build tree into a temporary prefix, configures examples/consumer against it
# with find_package(iac) and builds and runs custom_diagram there (compiles one file).
add_test(NAME example_find_package
         COMMAND ${CMAKE_COMMAND}
                 -DIAC_BINARY_DIR=${CMAKE_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/find_package_test
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package_test.cmake)
set_tests_properties(example_find_package PROPERTIES TIMEOUT 900 COST 10)
