// docs/diagnostics.md lists every code of lang/diagnostic_codes.def.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/paths.h"
#include "lang/diagnostic.h"

namespace intgrl {
namespace {

TEST(DiagnosticsDoc, EveryCodeIsInTheCatalogueTable) {
  std::ifstream in(std::string(intgrl::test::SourceDir()) + "/docs/diagnostics.md");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  ASSERT_FALSE(doc.empty());
  const lang::DiagCode all[] = {
#define DIAG(name, number, severity, summary) lang::DiagCode::name,
#include "lang/diagnostic_codes.def"
#undef DIAG
  };
  for (lang::DiagCode code : all) {
    EXPECT_NE(doc.find("| " + lang::DiagCodeName(code) + " |"), std::string::npos)
        << lang::DiagCodeName(code) << " (" << lang::DiagSummary(code) << ") is missing from docs/diagnostics.md";
  }
}

}  // namespace
}  // namespace intgrl
