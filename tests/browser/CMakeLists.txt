# The animation player in a real browser (ctest -L browser): animation_demo_pages writes
# demo pages and `iac run --animate` the animations of two real runs (fig4, and the ETS-VII
# releasing its target, ets7-release-iac); animation_test.py checks them in headless Chromium and
# exits 77 (skipped) when there is no Chromium. The expect-fail tests prove the checks catch
# a page with no bodies, a script error, and a browser without WebGL.
add_executable(animation_demo_pages animation_demo_pages.cc)
target_link_libraries(animation_demo_pages PRIVATE iac_diagrams iac_warnings)

find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "browser tests skipped: needs python3")
  return()
endif()
find_program(IAC_CHROMIUM NAMES chromium chromium-browser)
if(NOT IAC_CHROMIUM)
  set(IAC_CHROMIUM /usr/bin/chromium)  # absent: the test reports itself skipped
endif()

set(pages ${CMAKE_CURRENT_BINARY_DIR}/animations)
add_test(NAME animation_demo_pages COMMAND animation_demo_pages ${pages})
set_tests_properties(animation_demo_pages PROPERTIES FIXTURES_SETUP animation_pages
                                                     LABELS browser)

set(runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
add_test(NAME animation_runs
         COMMAND $<TARGET_FILE:iac> run fig4 ets7-release-iac --out ${runs} --animate)
set_tests_properties(animation_runs PROPERTIES FIXTURES_SETUP animation_pages LABELS browser
                                               TIMEOUT 600)

# iac_browser_test(NAME PAGE ARGS...): PAGE relative to this build folder.
function(iac_browser_test name page)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/animation_test.py
                   ${CMAKE_CURRENT_BINARY_DIR}/${page} --chromium ${IAC_CHROMIUM} ${ARGN})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED animation_pages LABELS browser
                                          SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
endfunction()

# A real arm with its meshes (Universal Robots' Collada files, tests/data/robots/): the page of
# `iac run --animate --package-path` draws them, so it looks otherwise than the same run's
# page without them (`iac animate` without the package: capsules).
set(meshes ${CMAKE_CURRENT_BINARY_DIR}/meshes)
set(packages example-robot-data=${PROJECT_SOURCE_DIR}/tests/data/robots/example-robot-data)
# The Kinova Jaco2 of tests/data/robots/, mounted on a servicer, holding its pose for 1 s.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/kinova.yaml "name: kinova
robot:
  urdf: ${PROJECT_SOURCE_DIR}/tests/data/robots/kinova.urdf
  end_effector: j2s6s200_end_effector
  mount: {spacecraft: {mass: 500}, position: [0, 0, 0.5]}
  initial: {joints: [0, 3.14, 3.14, 0, 0, 0]}
task: {kind: pose}
path: {segments: [{hold: {duration: 1}}]}
duration: 1
")
# The Panda of tests/data/robots/, whose visual meshes are not kept (10.5 MB of Collada, past
# a page's budget): drawn with its links' collision meshes (STL) instead.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/panda.yaml "name: panda
robot:
  urdf: ${PROJECT_SOURCE_DIR}/tests/data/robots/panda.urdf
  end_effector: panda_hand_tcp
  mount: {spacecraft: {mass: 500}, position: [0, 0, 0.5]}
  initial: {joints: [0, -0.5, 0, -2.0, 0, 1.6, 0.8]}
task: {kind: pose}
path: {segments: [{hold: {duration: 1}}]}
duration: 1
")
add_test(NAME animation_meshes
         COMMAND sh -c "$<TARGET_FILE:iac> run ur5-servicer-iac --out ${meshes} --animate --set duration=2 --package-path ${packages} && $<TARGET_FILE:iac> animate ${meshes}/ur5-servicer-iac.csv -o ${meshes}/capsules.html && $<TARGET_FILE:iac> run ${CMAKE_CURRENT_BINARY_DIR}/kinova.yaml --allow-any-path --out ${meshes} --animate --package-path ${packages} && $<TARGET_FILE:iac> animate ${meshes}/kinova.csv -o ${meshes}/kinova-capsules.html && $<TARGET_FILE:iac> run ${CMAKE_CURRENT_BINARY_DIR}/panda.yaml --allow-any-path --out ${meshes} --animate --package-path ${packages} && $<TARGET_FILE:iac> animate ${meshes}/panda.csv -o ${meshes}/panda-capsules.html")
set_tests_properties(animation_meshes PROPERTIES FIXTURES_SETUP animation_pages LABELS browser
                                                 TIMEOUT 600)

iac_browser_test(browser_animation_fig4 runs/fig4.html --times 0.25 6.5)
iac_browser_test(browser_animation_meshes meshes/ur5-servicer-iac.html --times 1 --window 640x480
                 --differs-from ${CMAKE_CURRENT_BINARY_DIR}/meshes/capsules.html)
iac_browser_test(browser_animation_kinova_meshes meshes/kinova.html --times 0.5 --window 640x480
                 --differs-from ${CMAKE_CURRENT_BINARY_DIR}/meshes/kinova-capsules.html)
iac_browser_test(browser_animation_panda_collision_meshes meshes/panda.html --times 0.5
                 --window 640x480 --differs-from ${CMAKE_CURRENT_BINARY_DIR}/meshes/panda-capsules.html)
# STL and OBJ meshes (the demo's links), against the same scene drawn with capsules.
iac_browser_test(browser_animation_stl_obj animations/meshes.html --times 0.5 4.75
                 --differs-from ${CMAKE_CURRENT_BINARY_DIR}/animations/spatial.html)
iac_browser_test(browser_animation_ets7 runs/ets7-release-iac.html --times 1 6)
iac_browser_test(browser_animation_planar animations/planar.html --times 0.25 6.5)
iac_browser_test(browser_animation_spatial animations/spatial.html --times 0.5 4.75)
iac_browser_test(browser_animation_fails_without_bodies animations/no_bodies.html --times 2
                 --expect-fail pixels)
iac_browser_test(browser_animation_fails_on_script_error runs/fig4.html --times 2
                 --inject-error --expect-fail dom)
iac_browser_test(browser_animation_fails_without_webgl runs/fig4.html --times 2
                 --no-webgl --expect-fail pixels)
# The differs check fails when the two pages look alike (the same page twice).
iac_browser_test(browser_animation_differs_fails_on_the_same_page meshes/capsules.html --times 1
                 --window 640x480 --differs-from ${CMAKE_CURRENT_BINARY_DIR}/meshes/capsules.html
                 --expect-fail differs)
