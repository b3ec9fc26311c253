// JUnit XML for CI systems (--junit REPORT.xml): one <testcase> per case,
// in a single <testsuite>; a case whose values differ or whose run failed
// has a <failure> whose message is the summary and the differences, one
// whose listing or expected file has errors or cannot be read an <error>
// whose message is the summary; the body holds the details, a line each. The layout is the one Jenkins, GitLab and GitHub's JUnit
// readers share (the Ant JUnit schema).
#pragma once

#include <string>
#include <vector>

#include "runtime/golden/case_runner.h"

namespace intgrl::golden {

std::string FormatJUnit(const std::vector<CaseResult>& results, const std::string& suite_name = "intgrl test");

// Text as XML character data or an attribute value: & < > " ' escaped, and
// the characters XML 1.0 does not allow (control characters other than tab,
// line feed and carriage return) written as '?'.
std::string XmlEscape(const std::string& text);

}  // namespace intgrl::golden
