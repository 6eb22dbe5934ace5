# Google Benchmark programs: performance targets live here, never in timed unit tests.
function(iac_benchmark name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cc AND TARGET ${ARGV1})
    add_executable(${name} ${name}.cc)
    target_link_libraries(${name} PRIVATE ${ARGN} benchmark::benchmark iac_warnings)
  endif()
endfunction()

if(IAC_BUILD_BENCHMARKS)  # timing only, no test: left out of the sanitizer build
  iac_benchmark(bench_framework iac_framework)
  iac_benchmark(bench_plant iac_plant)
endif()
if(TARGET bench_plant)
  target_compile_definitions(bench_plant PRIVATE IAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # robots/
  iac_uses_simbody(bench_plant)  # times bare Simbody beside the plant
endif()
iac_benchmark(bench_experiments iac_diagrams)
if(TARGET bench_experiments)
  iac_uses_simbody(bench_experiments)  # its hand-fused loop calls Simbody directly
endif()

iac_benchmark(bench_sweep iac_diagrams)

# The fused loop of bench_experiments must compute what the diagram computes.
if(TARGET bench_experiments)
  add_test(NAME bench_experiments_fused_agrees COMMAND bench_experiments --check)
  set_tests_properties(bench_experiments_fused_agrees PROPERTIES COST 20)  # two full runs
endif()
