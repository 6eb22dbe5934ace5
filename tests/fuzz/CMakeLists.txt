# Fuzz targets: every tests/fuzz/NAME_fuzz.cc is one (see README.md). In every build, each
# gets fuzz_replay_NAME (the target with corpus_replay.cc as main) and the ctest
# fuzz_corpus_NAME, which replays tests/corpus/NAME/ (seeds and regression inputs). With
# -DIAC_FUZZ=ON (clang only, see the top-level CMakeLists.txt), each also gets the libFuzzer
# program fuzz_NAME; `cmake --build B --target iac_fuzzers` builds them all.
if(NOT TARGET iac_diagrams)
  return()
endif()

file(GLOB iac_fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cc)
if(IAC_FUZZ)
  add_custom_target(iac_fuzzers)
endif()
foreach(source IN LISTS iac_fuzz_sources)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name ${name})
  # Every target links the whole library, so that a new target is one new file.
  # Never a unity build: the coverage allowlist names these files.
  add_executable(fuzz_replay_${name} ${source} corpus_replay.cc)
  set_target_properties(fuzz_replay_${name} PROPERTIES UNITY_BUILD OFF)
  target_link_libraries(fuzz_replay_${name} PRIVATE iac_diagrams iac_warnings)
  target_compile_definitions(fuzz_replay_${name} PRIVATE IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(corpus ${PROJECT_SOURCE_DIR}/tests/corpus/${name})
  if(NOT EXISTS ${corpus})
    message(STATUS "fuzz target ${name}: no corpus in ${corpus}; its replay test is skipped")
  endif()
  add_test(NAME fuzz_corpus_${name} COMMAND fuzz_replay_${name} ${corpus})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS fuzz_corpus SKIP_RETURN_CODE 77
                                                      TIMEOUT 600)
  if(NOT EXISTS ${corpus})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES DISABLED TRUE)
  endif()
  if(IAC_FUZZ)
    add_executable(fuzz_${name} ${source})
    set_target_properties(fuzz_${name} PROPERTIES UNITY_BUILD OFF)
    target_link_libraries(fuzz_${name} PRIVATE iac_diagrams iac_warnings)
    target_compile_definitions(fuzz_${name} PRIVATE IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(iac_fuzzers fuzz_${name})
  endif()
endforeach()
