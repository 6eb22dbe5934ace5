iac_library(iac_plant plant)
target_link_libraries(iac_plant PUBLIC iac_framework SimTKsimbody SimTKmath SimTKcommon)
# urdfdom reads URDF files; its tinyxml (linked by urdfdom_model) gives the XML line numbers.
target_link_libraries(iac_plant PRIVATE urdfdom::urdfdom_model)
