# A user's own project on an installed iac:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<iac prefix>
#   cmake --build build-consumer && build-consumer/custom_diagram
cmake_minimum_required(VERSION 3.25)
project(iac_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)  # Simbody 3.7's headers do not compile under C++20
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(iac REQUIRED)  # brings Eigen3, Boost and Simbody along

add_executable(custom_diagram ${CMAKE_CURRENT_SOURCE_DIR}/../custom_diagram.cc)
target_link_libraries(custom_diagram PRIVATE iac::iac_blocks iac::iac_plant iac::iac_framework)
