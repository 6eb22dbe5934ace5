iac_library(iac_diagrams diagrams)
target_link_libraries(iac_diagrams PUBLIC iac_blocks iac_plant iac_framework yaml-cpp)
# AnimationPage::DefaultPlayerDir falls back to this source tree's player files.
target_compile_definitions(iac_diagrams PRIVATE IAC_ANIMATE_DIR="${PROJECT_SOURCE_DIR}/scripts/animate")
# diagrams/scenario/shipped_scenarios.cc falls back to this source tree's scenarios/.
target_compile_definitions(iac_diagrams PRIVATE IAC_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
