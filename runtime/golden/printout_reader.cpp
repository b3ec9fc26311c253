// The printout reader (runtime/golden/printout_reader.h): a line at a time,
// each line classified as a header, a row or text.
#include "runtime/golden/printout_reader.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace intgrl::golden {
namespace {

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    // A form feed is a page break of a printout saved as text: a blank.
    for (char& c : line) {
      if (c == '\f' || c == '\r' || c == '\t') c = ' ';
    }
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> Tokens(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  std::string t;
  while (in >> t) tokens.push_back(t);
  return tokens;
}

bool IsCarriageControl(char c) { return c == ' ' || c == '0' || c == '1' || c == '-' || c == '+'; }

bool IsBlank(const std::string& line) { return line.find_first_not_of(' ') == std::string::npos; }

// A variable name as a header shows it: a FORTRAN name, or an array element
// C(3) as PRINT C(1-5) prints it.
bool IsName(const std::string& token) {
  if (token.empty() || !std::isalpha(static_cast<unsigned char>(token[0]))) return false;
  std::size_t at = 1;
  while (at < token.size() && (std::isalnum(static_cast<unsigned char>(token[at])) || token[at] == '_')) ++at;
  if (at == token.size()) return true;
  if (token[at] != '(' || token.back() != ')') return false;
  for (std::size_t k = at + 1; k + 1 < token.size(); ++k) {
    if (!std::isdigit(static_cast<unsigned char>(token[k])) && token[k] != ',') return false;
  }
  return token.size() > at + 2;
}

// Whether column 1 is carriage control: every line starts with a
// carriage-control character, and a header starts after it (a file without
// carriage control has its header's TIME in column 1).
bool UsesCarriageControl(const std::vector<std::string>& lines, const std::string& time_name) {
  bool header_after_column_1 = false;
  for (const std::string& line : lines) {
    if (IsBlank(line)) continue;
    if (!IsCarriageControl(line[0])) return false;
    std::vector<std::string> tokens = Tokens(line.substr(1));
    if (!tokens.empty() && tokens[0] == time_name) header_after_column_1 = true;
  }
  return header_after_column_1;
}

// The numbers of `tokens` from `first` on, or false if one is not a number.
bool ReadNumbers(const std::vector<std::string>& tokens, std::size_t first,
                 std::vector<PrintedNumber>& numbers) {
  numbers.clear();
  for (std::size_t k = first; k < tokens.size(); ++k) {
    std::optional<PrintedNumber> n = ReadPrintedNumber(tokens[k]);
    if (!n) return false;
    numbers.push_back(*n);
  }
  return true;
}

bool AllNames(const std::vector<std::string>& tokens, std::size_t first) {
  for (std::size_t k = first; k < tokens.size(); ++k) {
    if (!IsName(tokens[k])) return false;
  }
  return tokens.size() > first;
}

// A table as read, before it is given a run: a layout-A header and its
// rows, or one layout-B block.
struct ReadTable {
  std::vector<std::string> names;
  std::vector<ExpectedRow> rows;
  bool after_run_heading = false;  // intgrl's RUN n OF m came before it
};

bool SameNames(std::vector<std::string> a, std::vector<std::string> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

// Gives each table its run. A table goes on with the run of the table
// before it when its first time is later than that table's last (a page
// continued), or when it starts again but with names no table of the run
// had (a table printed after the run, OUTPUT's); a table that starts again
// with names the run already printed, or follows a RUN heading, starts the
// next run.
std::vector<ExpectedTable> AssignRuns(std::vector<ReadTable>& tables) {
  std::vector<ExpectedTable> out;
  std::vector<const ReadTable*> in_run;
  int run = 0;
  double last = 0.0;
  bool heading = false;  // a RUN heading before this table or an empty one before it
  for (ReadTable& t : tables) {
    heading = heading || t.after_run_heading;
    // A header with no rows (a title that reads like one: TIME RESPONSE OF A TANK).
    if (t.rows.empty()) continue;
    bool seen = false;
    for (const ReadTable* other : in_run) seen = seen || SameNames(other->names, t.names);
    const bool same_run = run > 0 && !heading && (t.rows.front().time.value > last || !seen);
    heading = false;
    if (!same_run) {
      ++run;
      in_run.clear();
    }
    in_run.push_back(&t);
    last = t.rows.back().time.value;
    out.push_back(ExpectedTable{run, t.rows});
  }
  return out;
}

// The reader's state between lines.
class Reader {
 public:
  explicit Reader(std::string time_name) : time_name_(std::move(time_name)) {}
  void Line(const std::string& body, int number);
  ExpectedRead Finish();

 private:
  enum class Table { None, Columns, Rows };
  void StartTable(std::vector<std::string> names);
  void ColumnRow(const std::vector<PrintedNumber>& numbers, int line);
  void TimeRow(const std::vector<PrintedNumber>& numbers, int line);
  void VariableRow(const std::string& name, const std::vector<PrintedNumber>& numbers, int line);
  void Error(int line, const std::string& message) {
    read_.errors.push_back("line " + std::to_string(line) + ": " + message);
  }

  std::string time_name_;
  ExpectedRead read_;
  std::vector<ReadTable> tables_;
  Table table_ = Table::None;
  bool run_heading_ = false;  // a RUN heading since the last table started
};

void Reader::StartTable(std::vector<std::string> names) {
  tables_.push_back(ReadTable{std::move(names), {}, run_heading_});
  run_heading_ = false;
}

void Reader::ColumnRow(const std::vector<PrintedNumber>& numbers, int line) {
  const std::vector<std::string> names = tables_.back().names;
  if (numbers.size() != names.size() + 1) {
    Error(line, std::to_string(numbers.size()) + " numbers under a header of " + time_name_ +
                    " and " + std::to_string(names.size()) + " names");
    return;
  }
  // A time not later than the row above, under the same header, starts
  // another table (another run, AssignRuns decides).
  if (!tables_.back().rows.empty() && !(numbers[0].value > tables_.back().rows.back().time.value)) {
    StartTable(names);
  }
  ExpectedRow row{numbers[0], {}, line};
  for (std::size_t k = 0; k < names.size(); ++k) row.values.push_back(ExpectedValue{names[k], numbers[k + 1]});
  tables_.back().rows.push_back(std::move(row));
}

void Reader::TimeRow(const std::vector<PrintedNumber>& numbers, int line) {
  StartTable({});
  for (std::size_t k = 0; k < numbers.size(); ++k) {
    if (k > 0 && !(numbers[k].value > numbers[k - 1].value)) {
      Error(line, "the times of a " + time_name_ + " row must increase");
      table_ = Table::None;
      return;
    }
    tables_.back().rows.push_back(ExpectedRow{numbers[k], {}, line});
  }
}

void Reader::VariableRow(const std::string& name, const std::vector<PrintedNumber>& numbers, int line) {
  ReadTable& table = tables_.back();
  if (numbers.size() > table.rows.size()) {
    Error(line, name + " has " + std::to_string(numbers.size()) + " values for " +
                    std::to_string(table.rows.size()) + " times");
    return;
  }
  table.names.push_back(name);
  for (std::size_t k = 0; k < numbers.size(); ++k) table.rows[k].values.push_back(ExpectedValue{name, numbers[k]});
}

void Reader::Line(const std::string& body, int number) {
  std::vector<std::string> tokens = Tokens(body);
  if (tokens.empty()) return;  // blank lines separate, they do not end a table
  std::vector<PrintedNumber> numbers;
  if (tokens[0] == time_name_ && AllNames(tokens, 1)) {
    table_ = Table::Columns;
    StartTable(std::vector<std::string>(tokens.begin() + 1, tokens.end()));
  } else if (tokens[0] == time_name_ && tokens.size() > 1 && ReadNumbers(tokens, 1, numbers)) {
    table_ = Table::Rows;
    TimeRow(numbers, number);
  } else if (table_ == Table::Columns && ReadNumbers(tokens, 0, numbers)) {
    ColumnRow(numbers, number);
  } else if (table_ == Table::Rows && IsName(tokens[0]) && tokens.size() > 1 &&
             ReadNumbers(tokens, 1, numbers)) {
    VariableRow(tokens[0], numbers, number);
  } else {
    // Text: a title, page header, banner, dump or plot line ends the table.
    table_ = Table::None;
    if (tokens[0] == "RUN" && tokens.size() > 1 && ReadPrintedNumber(tokens[1])) run_heading_ = true;
  }
}

ExpectedRead Reader::Finish() {
  read_.expected.tables = AssignRuns(tables_);
  if (read_.expected.ValueCount() == 0 && read_.errors.empty()) {
    read_.errors.push_back("no PRINT table: no line starts with " + time_name_ +
                           " and the names printed (layout A) or the print times (layout B)");
  }
  return std::move(read_);
}

}  // namespace

ExpectedRead ReadPrintout(const std::string& text, const std::string& time_name) {
  std::vector<std::string> lines = SplitLines(text);
  const bool carriage_control = UsesCarriageControl(lines, time_name);
  Reader reader(time_name);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string& line = lines[k];
    if (!carriage_control) {
      reader.Line(line, static_cast<int>(k + 1));
    } else if (!line.empty() && line[0] != '+') {
      reader.Line(line.substr(1), static_cast<int>(k + 1));
    }
  }
  return reader.Finish();
}

}  // namespace intgrl::golden
