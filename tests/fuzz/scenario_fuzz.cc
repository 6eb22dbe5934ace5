// Fuzz target (pending): scenario files. When the scenario reader lands, replace the line
// below by its call, e.g.
//
//   #include "diagrams/input_error.h"
//   #include "diagrams/scenario.h"
//   IAC_FUZZ_TARGET(text, iac::InputError) { iac::ReadScenarioText(text, "fuzz.yaml"); }
//
// and put a few valid scenario files into tests/corpus/scenario/ (the seeds). Nothing else
// changes: tests/fuzz/CMakeLists.txt builds every tests/fuzz/*_fuzz.cc, ctest replays
// tests/corpus/NAME/, and scripts/fuzz.sh fuzzes every target it finds.

#include "tests/fuzz/fuzz_target.h"

IAC_FUZZ_PENDING("scenario: no scenario reader yet (diagrams/ReadScenarioText)")
