#include "runtime/sweep/metric.h"

#include <algorithm>
#include <cctype>

#include "lang/expression_text.h"
#include "lang/suggest.h"
#include "runtime/api/model_impl.h"
#include "runtime/api/public_diagnostics.h"

namespace intgrl::sweep {
namespace {

lang::SourceSpan SpanOf(const lang::SourceFile& file, std::size_t begin, std::size_t length) {
  return lang::SourceSpan{lang::SourceLoc{file.id(), 1, static_cast<std::uint32_t>(begin + 1)},
                          static_cast<std::uint32_t>(std::max<std::size_t>(length, 1))};
}

bool IsColumnName(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// NAME=...: the column name, upper case; npos if there is none.
std::size_t ReadName(const lang::SourceFile& file, const std::vector<std::string>& taken,
                     const std::vector<Metric>& metrics, std::string& name, lang::DiagnosticSink& diags) {
  std::string_view text = file.line(1);
  std::size_t eq = text.find('=');
  std::string form = "a metric is NAME=REDUCER(expression), e.g. MAXE=max(abs(THE))";
  if (eq == std::string_view::npos) {
    diags.report(lang::DiagCode::MetricForm, SpanOf(file, 0, text.size()), "no '=': " + form);
    return std::string::npos;
  }
  name.clear();
  for (char c : text.substr(0, eq)) {
    if (c != ' ') name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  bool duplicate = std::find(taken.begin(), taken.end(), name) != taken.end() ||
                   std::any_of(metrics.begin(), metrics.end(), [&](const Metric& m) { return m.name == name; });
  if (!IsColumnName(name)) {
    diags.report(lang::DiagCode::MetricForm, SpanOf(file, 0, eq),
                 "'" + std::string(text.substr(0, eq)) + "' is not a column name (a letter, then letters, digits or _): " + form);
    return std::string::npos;
  }
  if (duplicate) {
    diags.report(lang::DiagCode::MetricForm, SpanOf(file, 0, eq),
                 name + " is already a column of the results (RUN, a swept name or another metric)");
    return std::string::npos;
  }
  return eq + 1;
}

// T of at(T, e), level of cross(e, level): a number, or an expression of
// numbers.
bool ReadConstant(const lang::Expr& e, const runtime::Program& program, double& value, lang::DiagnosticSink& diags) {
  std::optional<MetricExpr> c = MetricExpr::Compile(e, program, diags);
  if (!c) return false;
  if (!c->constant()) {
    diags.report(lang::DiagCode::MetricForm, e.span,
                 "this argument must be a number (it is read once, before the run), not an expression of the "
                 "listing's variables");
    return false;
  }
  value = c->Evaluate(0.0, nullptr);
  return true;
}

std::optional<Metric> ParseOne(const lang::SourceFile& file, const std::vector<std::string>& taken,
                               const std::vector<Metric>& done, const runtime::Program& program,
                               lang::DiagnosticSink& diags) {
  Metric m;
  std::size_t begin = ReadName(file, taken, done, m.name, diags);
  if (begin == std::string::npos) return std::nullopt;
  lang::ExprPtr e = lang::ParseExpressionText(file, begin, diags);
  if (!e) return std::nullopt;
  std::string reducers;
  for (const std::string& r : ReducerNames()) reducers += (reducers.empty() ? "" : ", ") + r;
  if (e->kind != lang::ExprKind::Call) {
    diags.report(lang::DiagCode::MetricForm, e->span,
                 "a metric is a reducer applied to an expression, e.g. max(abs(THE)); the reducers are " + reducers);
    return std::nullopt;
  }
  const ReducerInfo* r = FindReducer(e->name);
  if (r == nullptr) {
    diags.report(lang::DiagCode::MetricUnknownReducer, lang::SourceSpan{e->span.loc, static_cast<std::uint32_t>(e->name.size())},
                 e->name + " is not a reducer" + lang::DidYouMean(e->name, ReducerNames()) + " (the reducers are " +
                     reducers + ")");
    return std::nullopt;
  }
  if (static_cast<int>(e->args.size()) != r->arguments) {
    diags.report(lang::DiagCode::MetricForm, e->span,
                 std::string(r->name) + " takes " + std::to_string(r->arguments) +
                     (r->arguments == 1 ? " argument" : " arguments") + ": " + r->form);
    return std::nullopt;
  }
  m.reducer = r->kind;
  if (r->arguments == 2 && !ReadConstant(*e->args[1 - r->expression_argument], program, m.constant, diags)) {
    return std::nullopt;
  }
  std::optional<MetricExpr> x = MetricExpr::Compile(*e->args[r->expression_argument], program, diags);
  if (!x) return std::nullopt;
  m.expression = std::move(*x);
  return m;
}

}  // namespace

std::optional<std::vector<Metric>> ParseMetrics(const std::vector<std::string>& texts,
                                                const std::vector<std::string>& taken, const Model& model,
                                                std::vector<Diagnostic>& diagnostics, const std::string& source_name) {
  const runtime::Program& program = model.impl().in.program();
  lang::SourceManager sources;
  lang::DiagnosticSink diags;
  std::vector<Metric> metrics;
  bool ok = true;
  for (const std::string& text : texts) {
    const lang::SourceFile& file = *sources.file(sources.add(source_name, text));
    std::optional<Metric> m = ParseOne(file, taken, metrics, program, diags);
    if (m) {
      metrics.push_back(std::move(*m));
    } else {
      ok = false;
    }
  }
  diagnostics = runtime::ToPublic(diags, sources);
  if (!ok) return std::nullopt;
  return metrics;
}

std::optional<std::vector<Metric>> ParseMetrics(const std::vector<std::string>& texts,
                                                const std::vector<std::string>& taken, const Model& model,
                                                std::string& messages) {
  std::vector<Diagnostic> diagnostics;
  std::optional<std::vector<Metric>> metrics = ParseMetrics(texts, taken, model, diagnostics);
  messages = RenderAll(diagnostics);
  return metrics;
}

}  // namespace intgrl::sweep
