#include "tests/support/paths.h"

namespace intgrl::test {

const char* SourceDir() { return INTGRL_SOURCE_DIR; }
const char* IntgrlBinary() { return INTGRL_BINARY; }

}  // namespace intgrl::test
