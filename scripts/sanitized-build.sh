# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: the one sanitized build both use (so
# CI compiles the project once for the two stages). clang++ (libFuzzer is clang's) with
# -DIAC_FUZZ=ON: every target is compiled with AddressSanitizer and UndefinedBehaviorSanitizer,
# stopping at the first report (-fno-sanitize-recover=all); libFuzzer's coverage
# instrumentation (-fsanitize=fuzzer-no-link) goes only into the code the fuzz targets explore
# (tests/fuzz/coverage-allowlist.txt), and the fuzz programs are linked with libFuzzer.
# RelWithDebInfo at -O1 with line tables only (-gline-tables-only): what the sanitizers'
# stack traces need, and about a third less compile time than -O2 -g. Without the
# timing-only benchmarks; without MPI (OpenMPI's start-up allocations are never freed, and
# LeakSanitizer would report them in every `mpirun` of cli_test.sh; the sweep's MPI
# executor is tested in the Release build). A unity build, as scripts/build.sh's (the fuzzed
# files compiled alone, for the allowlist).
#
#   configure_sanitized_build DIR
sanitized_flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

configure_sanitized_build() {
  command -v clang++ >/dev/null || {
    echo "the sanitized build needs clang++ (Debian: clang, libclang-rt-14-dev)" >&2
    return 2
  }
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" -DIAC_FUZZ=ON \
    -DIAC_BUILD_BENCHMARKS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON -DCMAKE_UNITY_BUILD=ON >/dev/null
}
