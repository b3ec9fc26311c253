// JUnit XML (runtime/golden/junit.h).
#include "runtime/golden/junit.h"

#include <fmt/format.h>

namespace intgrl::golden {
namespace {

// classname and name, as JUnit readers show them: the folder with dots,
// and the stem (tests/golden/thesis/pd_step: tests.golden.thesis, pd_step).
void SplitName(const std::string& name, std::string& class_name, std::string& test_name) {
  const std::size_t slash = name.find_last_of('/');
  test_name = slash == std::string::npos ? name : name.substr(slash + 1);
  class_name = slash == std::string::npos ? "" : name.substr(0, slash);
  for (char& c : class_name) {
    if (c == '/') c = '.';
  }
  while (!class_name.empty() && class_name.front() == '.') class_name.erase(0, 1);
}

std::string Body(const CaseResult& r) {
  std::string body;
  for (const std::string& line : r.details) body += line + "\n";
  return body;
}

// The failure's message, which is what most CI pages show: the summary and,
// for differing values, the differences themselves ("3 of 60 values
// differ: run 1, TIME 6.00000, CIN: expected 10.000, got 0 ...; ..."). An
// error's diagnostics span several lines each; they stay in the body.
std::string Message(const CaseResult& r) {
  if (r.outcome != Outcome::Failed || r.details.empty()) return r.summary;
  std::string message = r.summary + ": ";
  for (std::size_t k = 0; k < r.details.size(); ++k) message += (k > 0 ? "; " : "") + r.details[k];
  return message;
}

std::string TestCaseElement(const CaseResult& r) {
  std::string class_name, test_name;
  SplitName(r.name, class_name, test_name);
  std::string open = fmt::format("    <testcase classname=\"{}\" name=\"{}\" time=\"{:.3f}\"", XmlEscape(class_name),
                                 XmlEscape(test_name), r.seconds);
  const char* element = r.outcome == Outcome::Failed ? "failure"
                        : r.outcome == Outcome::ListingError || r.outcome == Outcome::Unreadable ? "error"
                                                                                                   : nullptr;
  if (element == nullptr) return open + "/>\n";
  return fmt::format("{}>\n      <{} message=\"{}\" type=\"{}\">{}</{}>\n    </testcase>\n", open, element,
                     XmlEscape(Message(r)), element, XmlEscape(Body(r)), element);
}

// The length of the UTF-8 sequence at text[at], or 0 if it is not one (a
// listing in Latin-1 quoted by a diagnostic, say).
std::size_t Utf8Length(const std::string& text, std::size_t at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  const std::size_t length = lead >= 0xF0 && lead < 0xF5 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC2 ? 2 : 0;
  if (length == 0 || at + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((static_cast<unsigned char>(text[at + k]) & 0xC0) != 0x80) return 0;
  }
  return length;
}

}  // namespace

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (std::size_t at = 0; at < text.size(); ++at) {
    const char c = text[at];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      const std::size_t length = Utf8Length(text, at);
      out += length == 0 ? std::string("?") : text.substr(at, length);
      at += length == 0 ? 0 : length - 1;
      continue;
    }
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += (u < 0x20 && c != '\t' && c != '\n' && c != '\r') ? '?' : c;
    }
  }
  return out;
}

std::string FormatJUnit(const std::vector<CaseResult>& results, const std::string& suite_name) {
  std::size_t failures = 0, errors = 0;
  double seconds = 0.0;
  std::string cases;
  for (const CaseResult& r : results) {
    if (r.outcome == Outcome::Failed) ++failures;
    if (r.outcome == Outcome::ListingError || r.outcome == Outcome::Unreadable) ++errors;
    seconds += r.seconds;
    cases += TestCaseElement(r);
  }
  const std::string counts = fmt::format("tests=\"{}\" failures=\"{}\" errors=\"{}\" time=\"{:.3f}\"",
                                         results.size(), failures, errors, seconds);
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"{0}\" {1}>\n"
      "  <testsuite name=\"{0}\" {1} skipped=\"0\">\n{2}  </testsuite>\n</testsuites>\n",
      XmlEscape(suite_name), counts, cases);
}

}  // namespace intgrl::golden
