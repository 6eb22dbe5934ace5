iac_library(iac_plant plant)
target_link_libraries(iac_plant PUBLIC iac_framework)
iac_uses_simbody(iac_plant)
# plant/urdf/shipped_robots.cc falls back to this source tree's robots/.
target_compile_definitions(iac_plant PRIVATE IAC_ROBOT_DIR="${PROJECT_SOURCE_DIR}/robots")
# urdfdom reads URDF files; its tinyxml (linked by urdfdom_model) gives the XML line numbers.
target_link_libraries(iac_plant PRIVATE urdfdom::urdfdom_model)
# MuJoCo is the second engine (plant/mujoco/mujoco_model.h); no public header includes mujoco.h.
target_link_libraries(iac_plant PRIVATE mujoco::mujoco)
