iac_library(iac_blocks blocks)
target_link_libraries(iac_blocks PUBLIC iac_framework iac_plant)
