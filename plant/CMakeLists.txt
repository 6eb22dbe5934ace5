iac_library(iac_plant plant)
target_link_libraries(iac_plant PUBLIC iac_framework SimTKsimbody SimTKmath SimTKcommon)
