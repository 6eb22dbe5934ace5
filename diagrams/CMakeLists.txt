iac_library(iac_diagrams diagrams)
target_link_libraries(iac_diagrams PUBLIC iac_blocks iac_plant iac_framework yaml-cpp)
