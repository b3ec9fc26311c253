// Running a small FST listing and keeping what its WRITE and PRINT
// statements print (tests/unit/fst_write_test.cpp,
// tests/unit/fst_fortran_character_test.cpp).
#pragma once

#include <memory>
#include <sstream>
#include <string>

#include "intgrl/model.h"
#include "intgrl/writers.h"
#include "tests/support/run_helpers.h"

namespace intgrl::testing {

struct Printed {
  bool loaded = false;
  RunStatus status = RunStatus::InputError;
  std::string text;  // the text observer's
  std::string both;  // RES.DAT and the text on one stream
  std::string diagnostics;
};

inline Printed RunPrinting(const std::string& listing, Tier tier) {
  Printed out;
  LoadResult loaded = LoadString("model.fst", listing);
  out.diagnostics = RenderAll(loaded.diagnostics);
  if (!loaded) return out;
  out.loaded = true;
  std::ostringstream text, both;
  std::unique_ptr<Observer> alone = MakeTextWriter(text);
  std::unique_ptr<Observer> res = MakeResDatWriter(*loaded.model, both);
  std::unique_ptr<Observer> beside = MakeTextWriter(both);
  ObserverList list;
  list.Add(alone.get());
  list.Add(res.get());
  list.Add(beside.get());
  RunOptions options;
  options.tier = tier;
  options.code_cache = false;
  RunOutcome outcome = loaded.model->Run(options, list);
  out.status = outcome.status;
  out.text = text.str();
  out.both = both.str();
  out.diagnostics += RenderAll(outcome.diagnostics);
  return out;
}

// A listing whose DYNAMIC calls SUB(X, Y) once per step, at TIME 0 and 1
// (X = 7); `body` is SUB's statements before Y = X, `after` the
// subprograms that follow SUB.
inline std::string OneShot(const std::string& body, const std::string& after = "") {
  return std::string("DEFINE_CALL SUB(INPUT, OUTPUT)\nTIMER STTIME = 0.; FINTIM = 1.; DELT = 1.; PRDEL = 1.\n"
                     "TRANSLATION_GENERAL DRIVER='EUDRIV'\nPRINT Y\nPARAM X = 7.\nDYNAMIC\n   CALL SUB(X, Y)\nEND\n"
                     "STOP\n      SUBROUTINE SUB(X, Y)\n") +
         body + "      Y = X\n      END\n" + after;
}

// `listing` is refused with `code`, at `where` (file:line:column), the
// message holding `message`.
inline void ExpectRefused(const std::string& listing, const std::string& code, const std::string& where,
                          const std::string& message, const std::string& context) {
  LoadResult loaded = LoadString("model.fst", listing);
  std::string all = RenderAll(loaded.diagnostics);
  EXPECT_FALSE(loaded) << context;
  bool found = false;
  for (const Diagnostic& d : loaded.diagnostics) found = found || d.code == code;
  EXPECT_TRUE(found) << context << all;
  EXPECT_NE(all.find(where), std::string::npos) << context << all;
  EXPECT_NE(all.find(message), std::string::npos) << context << all;
}

}  // namespace intgrl::testing
