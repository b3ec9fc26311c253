// Legacy decks arrive OCR'd: look-alike characters swapped, characters
// lost or stray ones added, cards run together, the deck cut off part-way.
// This test damages the thesis listings that way, deterministically, and
// checks what issue 6 promises for any input: no crash; a listing that does
// not load has an error; every message points at a real place in the file
// (line and column inside it) and is rendered with its source line and a
// caret; a listing that still loads runs to an end intgrl names, and two
// runs of it print the same bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/api/interpreter.h"
#include "tests/fuzz/fuzz_harness.h"
#include "tests/support/run_helpers.h"

namespace intgrl {
namespace {

// Characters OCR takes for one another on line-printer listings.
constexpr std::pair<char, char> kLookAlikes[] = {
    {'O', '0'}, {'I', '1'}, {'l', '1'}, {'S', '5'}, {'B', '8'}, {'Z', '2'}, {',', '.'},
    {'(', 'C'}, {')', 'J'}, {'=', '-'}, {'*', '+'}, {'.', ' '}, {'E', 'F'}, {'G', '6'}};
constexpr const char kStrays[] = "~'`^|\"!;:{}[]#$%&_?\\";

std::string ReadListing(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// One of the kinds of damage above at a random place.
void Damage(std::string& text, std::mt19937& rng) {
  if (text.empty()) return;
  std::uniform_int_distribution<std::size_t> where(0, text.size() - 1);
  const std::size_t at = where(rng);
  switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
    case 0:
    case 1:  // a look-alike, in either direction
      for (const auto& [a, b] : kLookAlikes) {
        if (text[at] == a) { text[at] = b; return; }
        if (text[at] == b) { text[at] = a; return; }
      }
      text[at] = kStrays[at % (sizeof kStrays - 1)];
      return;
    case 2: text.erase(at, 1); return;
    case 3: text.insert(at, 1, kStrays[rng() % (sizeof kStrays - 1)]); return;
    case 4:  // two cards run together, or one split
      if (std::size_t nl = text.find('\n', at); nl != std::string::npos) {
        text.erase(nl, 1);
      } else {
        text.insert(at, 1, '\n');
      }
      return;
    default: text.resize(at); return;  // the rest of the deck is lost
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Every message with a location points inside the file; the front end's
// and the run's errors all have one, except the limits of the command line.
void ExpectLocated(const Interpreter& in, const std::vector<std::string>& lines) {
  for (const lang::Diagnostic& d : in.diagnostics().all()) {
    const bool command_line = d.code == lang::DiagCode::StepLimit || d.code == lang::DiagCode::Timeout;
    if (!d.span.loc.valid()) {
      EXPECT_TRUE(command_line || d.severity != lang::Severity::Error)
          << lang::DiagCodeName(d.code) << " without a location: " << d.message;
      continue;
    }
    ASSERT_GE(d.span.loc.line, 1u) << d.message;
    ASSERT_LE(d.span.loc.line, std::max<std::size_t>(lines.size(), 1)) << d.message;
    const std::size_t length = lines.empty() ? 0 : lines[d.span.loc.line - 1].size();
    EXPECT_GE(d.span.loc.col, 1u) << d.message;
    EXPECT_LE(d.span.loc.col, length + 1) << d.message;
  }
}

// The PRINT table and the CSV of a bounded run, and how it ended.
std::string RunOnce(const std::string& text, runtime::RunStatus& status) {
  Options options;
  options.limits.max_steps = 400;
  options.limits.max_evaluations = 4000;
  Interpreter in(options);
  if (!in.LoadString("deck.csmp", text)) return "";
  const std::string output = fuzz::RunToText(in, status);
  ExpectLocated(in, Lines(text));
  return output + in.RenderDiagnostics();
}

TEST(OcrDamage, EveryDamagedThesisListingIsDiagnosedOrRuns) {
  std::mt19937 rng(20261215);
  int loaded = 0, refused = 0;
  for (const auto& entry : std::filesystem::directory_iterator(testing::SourcePath("examples/thesis"))) {
    if (entry.path().extension() != ".csmp") continue;
    const std::string original = ReadListing(entry.path());
    for (int variant = 0; variant < 40; ++variant) {
      std::string text = original;
      const int damages = 1 + variant % 3;
      for (int k = 0; k < damages; ++k) Damage(text, rng);
      SCOPED_TRACE(entry.path().filename().string() + " variant " + std::to_string(variant) + ":\n" + text);
      Interpreter in;
      const bool ok = in.LoadString("deck.csmp", text);
      const std::vector<std::string> lines = Lines(text);
      ExpectLocated(in, lines);
      if (!ok) {
        ++refused;
        EXPECT_TRUE(in.diagnostics().has_errors());
        const std::string shown = in.RenderDiagnostics();
        EXPECT_TRUE(testing::Has(shown, "deck.csmp:")) << shown;
        EXPECT_TRUE(testing::Has(shown, "^")) << shown;
        continue;
      }
      ++loaded;
      runtime::RunStatus first = runtime::RunStatus::InputError, second = runtime::RunStatus::InputError;
      const std::string a = RunOnce(text, first);
      const std::string b = RunOnce(text, second);
      EXPECT_EQ(first, second);
      EXPECT_EQ(a, b);  // bit-stable, whatever the damage did to the model
    }
  }
  // Both outcomes occur: many damages leave a valid listing (a changed
  // comment, a look-alike in a number), many do not.
  EXPECT_GT(loaded, 10);
  EXPECT_GT(refused, 10);
}

}  // namespace
}  // namespace intgrl
