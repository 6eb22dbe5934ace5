// Fuzz target (pending): sweep files. When the sweep reader lands, replace the line
// below by its call, e.g.
//
//   #include "diagrams/input_error.h"
//   #include "diagrams/sweep.h"
//   IAC_FUZZ_TARGET(text, iac::InputError) { iac::ReadSweepText(text, "fuzz.yaml"); }
//
// and put a few valid sweep files into tests/corpus/sweep/ (the seeds). Nothing else
// changes: tests/fuzz/CMakeLists.txt builds every tests/fuzz/*_fuzz.cc, ctest replays
// tests/corpus/NAME/, and scripts/fuzz.sh fuzzes every target it finds.

#include "tests/fuzz/fuzz_target.h"

IAC_FUZZ_PENDING("sweep: no sweep reader yet (diagrams/ReadSweepText)")
