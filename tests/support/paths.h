// Where the tests find the project's files and the intgrl binary. Defined in
// paths.cpp, the one file compiled with the build's paths, so that the test
// sources themselves do not depend on where the checkout is.
#pragma once

namespace intgrl::test {

const char* SourceDir();     // the project's root
const char* IntgrlBinary();  // the intgrl executable of this build

}  // namespace intgrl::test
