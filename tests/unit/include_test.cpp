// INCLUDE 'path' (lang/include_cards.h), '!' end-of-line comments and '_'
// in names: intgrl's conveniences for writing models as files of their own,
// and CSMP III's strictness without them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/api/interpreter.h"
#include "tests/support/run_helpers.h"

namespace intgrl {
namespace {

using lang::DiagCode;
using lang::Severity;
using testing::ExpectDiagnosticAt;
using testing::Has;

// A directory of listing files, removed at the end of the test.
class Files {
 public:
  Files() {
    char name[] = "/tmp/intgrl-include-XXXXXX";
    dir_ = mkdtemp(name);
  }
  ~Files() { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& relative, const std::string& text) {
    std::filesystem::path p = std::filesystem::path(dir_) / relative;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

 private:
  std::string dir_;
};

// The friction MACRO of a shared file, used by a model in another
// directory: the path is relative to the including file.
constexpr const char* kFrictionFile = R"(* Shared friction model: a viscous drag FF = MU*V.
MACRO FF=FRIC(V,MU)
FF = MU*V
ENDMAC
)";

// V' = -FF = -0.5 V, V(0) = 1: V(1) = EXP(-0.5) = 0.60653.
constexpr const char* kModel = R"(TITLE INCLUDED FRICTION
INCLUDE '../lib/friction.csmp'
PARAM MU=0.5
F = FRIC(V, MU)
V = INTGRL(1.0, -F)
TIMER FINTIM=1.0, DELT=0.01, PRDEL=0.5
METHOD RKSFX
PRINT V
END
STOP
)";

TEST(Include, ReadsTheCardsOfTheFileInPlaceRelativeToTheIncludingFile) {
  Files files;
  files.Write("lib/friction.csmp", kFrictionFile);
  std::string model = files.Write("models/model.csmp", kModel);
  Interpreter in;
  ASSERT_TRUE(in.LoadFile(model)) << in.RenderDiagnostics();
  runtime::SeriesRecorder recorder;
  ASSERT_EQ(in.Run(recorder), runtime::RunStatus::Ok) << in.RenderDiagnostics();
  // RKSFX (RK4) with DELT 0.01 is within 1e-9 of EXP(-0.5).
  EXPECT_NEAR(testing::Last(recorder.runs()[0], "V"), std::exp(-0.5), 1e-9);
}

TEST(Include, ADiagnosticInsideShowsTheIncludedLineAndWhereItWasIncluded) {
  Files files;
  files.Write("lib/friction.csmp", "MACRO FF=FRIC(V,MU)\nFF = MU*V $ 2\nENDMAC\n");
  std::string model = files.Write("models/model.csmp", kModel);
  Interpreter in;
  EXPECT_FALSE(in.LoadFile(model));
  ExpectDiagnosticAt(in, DiagCode::IllegalCharacter, Severity::Error, 2, 11);
  std::string text = in.RenderDiagnostics();
  EXPECT_TRUE(Has(text, "friction.csmp:2:11: error[E0111]")) << text;
  EXPECT_TRUE(Has(text, "    2 | FF = MU*V $ 2\n")) << text;
  EXPECT_TRUE(Has(text, model + ":2:9: note: included from " + model + ":2\n")) << text;
  EXPECT_TRUE(Has(text, "    2 | INCLUDE '../lib/friction.csmp'\n")) << text;
}

TEST(Include, AMissingFileIsALocatedError) {
  Files files;
  std::string model = files.Write("models/model.csmp", kModel);
  Interpreter in;
  EXPECT_FALSE(in.LoadFile(model));
  ExpectDiagnosticAt(in, DiagCode::IncludeFailed, Severity::Error, 2, 9);
  EXPECT_TRUE(Has(in.RenderDiagnostics(), "cannot read the INCLUDE file")) << in.RenderDiagnostics();
}

TEST(Include, ACycleIsALocatedErrorAndEnds) {
  Files files;
  files.Write("a.csmp", "INCLUDE 'b.csmp'\n");
  files.Write("b.csmp", "X = 1.0\n  INCLUDE 'a.csmp'\n");
  std::string model = files.Write("model.csmp", "INCLUDE 'a.csmp'\nY = INTGRL(1.0, -Y)\nTIMER FINTIM=1.0\nEND\n");
  Interpreter in;
  EXPECT_FALSE(in.LoadFile(model));
  // b.csmp's INCLUDE 'a.csmp' closes the cycle model -> a -> b -> a.
  ExpectDiagnosticAt(in, DiagCode::IncludeFailed, Severity::Error, 2, 11);
  std::string text = in.RenderDiagnostics();
  EXPECT_TRUE(Has(text, "b.csmp:2:11: error[E1084]")) << text;
  EXPECT_TRUE(Has(text, "cycle")) << text;
}

// '!' comments: Y' = -K Y with K = 2 (the '!' text would be a syntax error).
constexpr const char* kBangDeck = R"(TITLE BANG COMMENTS!  (TITLE text keeps its '!')
PARAM K = 2.0      ! the rate, 1/s
DERIVATIVE
Y_DOT = -K*Y       ! '_' in a name
Y = INTGRL(1.0, Y_DOT) ! the state
CONTRL FINTIM=1.0, DELT=0.01
METHOD RKSFX
PRINT Y
END
)";

TEST(BangComments, EndTheLineInADslVsDeck) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("model.csmp", kBangDeck)) << in.RenderDiagnostics();
  runtime::SeriesRecorder recorder;
  ASSERT_EQ(in.Run(recorder), runtime::RunStatus::Ok);
  EXPECT_NEAR(testing::Last(recorder.runs()[0], "Y"), std::exp(-2.0), 1e-8);
  EXPECT_EQ(in.listing().runs[0].title.value_or(""), "BANG COMMENTS!  (TITLE text keeps its '!')");
}

TEST(BangComments, AreIllegalInAStrictCsmp3Deck) {
  Options options;
  options.dialect = lang::Dialect::Csmp3;
  Interpreter in(options);
  EXPECT_FALSE(in.LoadString("model.csmp", "PARAM K=2.0 ! rate\nY = INTGRL(1.0, -K*Y)\nTIMER FINTIM=1.0\nEND\n"));
  EXPECT_TRUE(in.diagnostics().has_errors());
}

TEST(Underscores, AreRefusedInACsmp3DeckWithMessage111) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp", "Y = INTGRL(1.0, -Y)\nY_2 = 2*Y\nTIMER FINTIM=1.0\nPRINT Y_2\nEND\n"));
  ExpectDiagnosticAt(in, DiagCode::IllegalCharacter, Severity::Error, 2, 1);
  EXPECT_TRUE(Has(in.RenderDiagnostics(), "DSL/VS extension")) << in.RenderDiagnostics();
}

// An array is refused once, where STORAGE declares it, not at each of its
// elements (which had no location but the first's).
TEST(Underscores, InAnArrayAreRefusedOnceWhereItIsDeclared) {
  Interpreter in;
  EXPECT_FALSE(in.LoadString("model.csmp",
                             "STORAGE A_B(3)\nINITIAL\n      A_B(1) = 1.0\nDYNAMIC\n"
                             "      X = INTGRL(0.0, A_B(1))\nTIMER FINTIM=1.0\nPRINT X\nEND\n"));
  const std::string text = in.RenderDiagnostics();
  ExpectDiagnosticAt(in, DiagCode::IllegalCharacter, Severity::Error, 1, 9);
  EXPECT_TRUE(Has(text, "'_' in the name A_B is a DSL/VS extension")) << text;
  int refusals = 0;
  for (const auto& d : in.diagnostics().all()) refusals += d.code == DiagCode::IllegalCharacter ? 1 : 0;
  EXPECT_EQ(refusals, 1) << text;
}

}  // namespace
}  // namespace intgrl
