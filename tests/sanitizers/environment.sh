# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: how AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer report. Every report stops the program (halt_on_error; the
# builds also compile with -fno-sanitize-recover=all) with a stack trace, so a test or a
# fuzz run fails at the first one. Suppressions (lsan.supp, ubsan.supp beside this file) may
# name only third-party code (Simbody, MuJoCo, urdfdom, tinyxml, yaml-cpp), each with why.
iac_sanitizers_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:abort_on_error=0:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=0:print_suppressions=0"
export LSAN_OPTIONS="suppressions=$iac_sanitizers_dir/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$iac_sanitizers_dir/ubsan.supp:print_suppressions=0"
unset iac_sanitizers_dir
