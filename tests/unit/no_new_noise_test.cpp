// The checks of issue 13 add no noise to ordinary listings: the thesis's
// listings load clean under --werror, and no listing the other unit tests
// write (every R"(...)" literal of tests/unit/*.cpp, CSMP III and DSL/VS
// alike, as tests/fuzz/gather_corpus.sh collects them) draws one of the new
// mistake diagnostics, except those listed below with the reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/api/interpreter.h"
#include "tests/support/paths.h"

namespace intgrl {
namespace {

using lang::DiagCode;

std::string ReadText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::filesystem::path> ThesisListings() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(test::SourceDir()) + "/examples/thesis")) {
    if (e.path().extension() == ".csmp") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every listing of examples/ and tests/golden/ (the golden cases' CSMP III
// and DSL/VS decks) loads clean under --werror too. A file of MACROs in a
// macros/ folder (examples/seeker/macros/friction.csmp) is no listing of
// its own: it is loaded, and checked, by the listings that INCLUDE it.
TEST(NoNewNoise, TheExampleAndGoldenListingsLoadCleanUnderWerror) {
  std::vector<std::filesystem::path> listings;
  for (const char* dir : {"/examples", "/tests/golden"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(test::SourceDir()) + dir)) {
      if (e.path().parent_path().filename() == "macros") continue;
      if (e.path().extension() == ".csmp") listings.push_back(e.path());
    }
  }
  std::sort(listings.begin(), listings.end());
  ASSERT_GE(listings.size(), 10u);
  for (const auto& p : listings) {
    Options options;
    options.werror = true;
    Interpreter in(options);
    EXPECT_TRUE(in.LoadFile(p.string())) << p << "\n" << in.RenderDiagnostics();
  }
}

TEST(NoNewNoise, TheThesisListingsLoadCleanUnderWerror) {
  std::vector<std::filesystem::path> listings = ThesisListings();
  ASSERT_EQ(listings.size(), 6u);
  for (const auto& p : listings) {
    Options options;
    options.werror = true;
    Interpreter in(options);
    EXPECT_TRUE(in.LoadFile(p.string())) << p << "\n" << in.RenderDiagnostics();
    EXPECT_TRUE(in.diagnostics().all().empty()) << p << "\n" << in.RenderDiagnostics();
  }
}

// The R"(...)" literals of a test source, in order.
std::vector<std::string> RawStrings(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t at = text.find("R\"("); at != std::string::npos; at = text.find("R\"(", at)) {
    std::size_t end = text.find(")\"", at + 3);
    if (end == std::string::npos) break;
    out.push_back(text.substr(at + 3, end - at - 3));
    at = end + 2;
  }
  return out;
}

bool IsMistakeDiagnostic(const lang::Diagnostic& d) {
  switch (d.code) {
    case DiagCode::NotAMacro:
    case DiagCode::MisspelledCard:
    case DiagCode::DataNameAssigned:
    case DiagCode::IntegerDivision:
    case DiagCode::IncludeFailed:
      return true;
    case DiagCode::UnknownStatement:  // the card-slip form of E1001 (lang/card_typos.h)
      return d.message.find("is not a card intgrl knows") != std::string::npos;
    default:
      return false;
  }
}

TEST(NoNewNoise, NoTestListingDrawsAMistakeDiagnosticUnlessItIsAbout) {
  // Justified: optimize_test.cpp's first listing sets the REAL I = 7/2 to
  // test FORTRAN's integer division (I is 3); W1083 is what a user writing
  // that should see.
  const std::set<std::string> justified = {"optimize_test.cpp#1 W1083"};
  // The files whose listings are written to draw them.
  const std::set<std::string> about_mistakes = {"mistakes_test.cpp", "mistakes_cli_test.cpp",
                                                "include_test.cpp", "no_new_noise_test.cpp"};
  int listings = 0;
  std::vector<std::filesystem::directory_entry> sources;
  for (const char* dir : {"/tests/unit", "/tests/cli"}) {
    for (const auto& e : std::filesystem::directory_iterator(std::string(test::SourceDir()) + dir)) sources.push_back(e);
  }
  for (const auto& e : sources) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".cpp" || about_mistakes.contains(name)) continue;
    std::vector<std::string> texts = RawStrings(ReadText(e.path()));
    for (std::size_t k = 0; k < texts.size(); ++k) {
      Interpreter in;
      in.LoadString(name + "#" + std::to_string(k + 1), texts[k]);
      ++listings;
      for (const lang::Diagnostic& d : in.diagnostics().all()) {
        const std::string key = name + "#" + std::to_string(k + 1) + " " + lang::DiagCodeName(d.code);
        if (justified.contains(key)) continue;
        EXPECT_FALSE(IsMistakeDiagnostic(d)) << name << " listing " << k + 1 << ":\n" << in.RenderDiagnostics();
      }
    }
  }
  // tests/fuzz/gather_corpus.sh finds this many literals; not all are listings, and a
  // fragment that is none draws other diagnostics, which are not counted here.
  EXPECT_GT(listings, 100);
}

}  // namespace
}  // namespace intgrl
