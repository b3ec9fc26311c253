// RENAME (csmp-language.md 2.6, 5.5): `RENAME TIME=DISP, DELT=DELTX` makes
// the system variables known by new names. A deck written with the new names
// must give the same numbers as the deck written with the old ones, the
// headings must use the new names, and a RENAME that names no system
// variable, or takes a name another system variable has, is a located error.
#include <sstream>

#include "tests/support/run_helpers.h"

namespace intgrl::testing {
namespace {

using lang::DiagCode;

// X' = K*TIME from X(0) = 0 is X = K*TIME**2/2; RK4 integrates a quadratic
// exactly, so with K = 2 X is TIME**2 at every print time (up to rounding).
// Y reads DELT.
const char* kPlain = R"(TITLE PLAIN
PARAM K=2.
X=INTGRL(0.,K*TIME)
Y=10.*DELT
TIMER FINTIM=1.,DELT=0.01,PRDEL=0.1
METHOD RKSFX
PRINT X,Y
END
STOP
)";

const char* kRenamed = R"(TITLE RENAMED
RENAME TIME=DISP, DELT=DELTX
PARAM K=2.
X=INTGRL(0.,K*DISP)
Y=10.*DELTX
TIMER FINTIM=1.,DELTX=0.01,PRDEL=0.1
METHOD RKSFX
PRINT X,Y
END
STOP
)";

TEST(Rename, RenamedDeckGivesTheSameNumbers) {
  RunOutput plain = RunText(kPlain);
  RunOutput renamed = RunText(kRenamed);
  ASSERT_TRUE(plain.loaded) << plain.diagnostics;
  ASSERT_TRUE(renamed.loaded) << renamed.diagnostics;
  ASSERT_EQ(plain.status, runtime::RunStatus::Ok);
  ASSERT_EQ(renamed.status, runtime::RunStatus::Ok);
  const runtime::Series& a = plain.runs.at(0);
  const runtime::Series& b = renamed.runs.at(0);
  ASSERT_EQ(a.times.size(), 11u);
  ASSERT_EQ(a.times, b.times);
  for (std::size_t k = 0; k < a.times.size(); ++k) {
    EXPECT_EQ(a.rows[k], b.rows[k]) << "at TIME " << a.times[k];
    double t = a.times[k];
    EXPECT_NEAR(b.rows[k][b.column("X")], t * t, 1e-13) << "at TIME " << t;
    EXPECT_NEAR(b.rows[k][b.column("Y")], 0.1, 1e-15);
  }
}

// After RENAME the old name is an ordinary variable: setting TIME does not
// touch the clock.
TEST(Rename, OldNameIsFreeForTheModel) {
  RunOutput out = RunText(R"(RENAME TIME=DISP
TIME=5.
X=INTGRL(0.,TIME)
TIMER FINTIM=1.,DELT=0.25,PRDEL=0.5
METHOD RECT
PRINT X,TIME
END
STOP
)");
  ASSERT_TRUE(out.loaded) << out.diagnostics;
  ASSERT_EQ(out.status, runtime::RunStatus::Ok);
  const runtime::Series& s = out.runs.at(0);
  ASSERT_EQ(s.times, (std::vector<double>{0.0, 0.5, 1.0}));
  // X' = 5 everywhere: RECT is exact, X = 5*DISP.
  EXPECT_DOUBLE_EQ(ValueAt(s, "X", 1.0), 5.0);
  EXPECT_DOUBLE_EQ(ValueAt(s, "TIME", 1.0), 5.0);
}

// The PRINT table's TIME column and the CSV header take the new name.
TEST(Rename, HeadingsUseTheNewName) {
  Interpreter in;
  ASSERT_TRUE(in.LoadString("rename.csmp", kRenamed)) << in.RenderDiagnostics();
  std::ostringstream table, csv;
  runtime::PrintTableWriter print(table);
  runtime::CsvWriter csv_writer(csv, false);
  runtime::ObserverList both;
  both.Add(&print);
  both.Add(&csv_writer);
  ASSERT_EQ(in.Run(both), runtime::RunStatus::Ok);
  EXPECT_NE(table.str().find("\nDISP          X             Y\n"), std::string::npos) << table.str();
  EXPECT_EQ(table.str().find("TIME          X"), std::string::npos) << table.str();
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')), "DISP,X,Y");
}

struct BadRename {
  const char* text;
  DiagCode code;
  std::uint32_t line, col;
};

TEST(Rename, BadCardsAreLocatedAndCoded) {
  const BadRename cases[] = {
      // Not a system variable.
      {"RENAME TIMX=DISP\nX=1.\nEND\n", DiagCode::BadRename, 1, 8},
      // The new name is another system variable's.
      {"RENAME TIME=DELT\nX=1.\nEND\n", DiagCode::BadRename, 1, 13},
      {"RENAME DELT=DT, TIME=DT\nX=1.\nEND\n", DiagCode::BadRename, 1, 22},
      // Renamed twice.
      {"RENAME TIME=T1\nRENAME TIME=T2\nX=1.\nEND\n", DiagCode::BadRename, 2, 8},
      // Not NAME=NAME.
      {"RENAME TIME\nX=1.\nEND\n", DiagCode::Syntax, 1, 12},
      {"RENAME TIME=2.\nX=1.\nEND\n", DiagCode::Syntax, 1, 13},
      {"RENAME\nX=1.\nEND\n", DiagCode::Syntax, 1, 7},
      // A translation card: it cannot follow END.
      {"X=1.\nEND\nRENAME TIME=DISP\nEND\n", DiagCode::OutOfSequence, 3, 1},
      // The new name is the system variable: it cannot be assigned.
      {"RENAME TIME=DISP\nDISP=1.\nEND\n", DiagCode::MisplacedStatement, 2, 1},
  };
  for (const BadRename& c : cases) {
    Interpreter in;
    EXPECT_FALSE(in.LoadString("bad.csmp", c.text)) << c.text;
    const lang::Diagnostic* found = nullptr;
    for (const lang::Diagnostic& d : in.diagnostics().all()) {
      if (d.severity == lang::Severity::Error) {
        found = &d;
        break;
      }
    }
    ASSERT_NE(found, nullptr) << c.text;
    EXPECT_EQ(found->code, c.code) << c.text << in.RenderDiagnostics();
    EXPECT_EQ(found->span.loc.line, c.line) << c.text << in.RenderDiagnostics();
    EXPECT_EQ(found->span.loc.col, c.col) << c.text << in.RenderDiagnostics();
  }
}

}  // namespace
}  // namespace intgrl::testing
