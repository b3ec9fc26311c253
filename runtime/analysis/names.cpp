// Checking analysis names against the listing.
#include "runtime/analysis/names.h"

#include "lang/suggest.h"

namespace intgrl::analysis {
namespace {

bool IsTranslatorName(const std::string& name) { return name.size() > 2 && name.compare(0, 2, "ZZ") == 0; }

bool Settable(const lang::Symbol& s) {
  return s.kind == lang::SymbolKind::Data || (s.kind == lang::SymbolKind::Variable && !s.assigned);
}

bool Fits(const lang::Symbol& s, const std::string& name, NameRole role) {
  if (IsTranslatorName(name)) return false;
  return role == NameRole::Output ? true : Settable(s);
}

std::string WhatItIs(const lang::Symbol& s) {
  switch (s.kind) {
    case lang::SymbolKind::State: return "an integrator output (a state)";
    case lang::SymbolKind::System: return "a system variable";
    case lang::SymbolKind::Predefined:
    case lang::SymbolKind::Variable:
    case lang::SymbolKind::Data: break;
  }
  return "computed by the listing";
}

}  // namespace

std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates) {
  return lang::DidYouMean(name, candidates);
}

std::vector<std::string> NamesFor(const lang::CheckedModel& model, NameRole role) {
  std::vector<std::string> names;
  for (int id = 0; id < static_cast<int>(model.symbols.size()); ++id) {
    std::string name = model.symbol_name(id);
    if (Fits(model.symbols[static_cast<std::size_t>(id)], name, role)) names.push_back(std::move(name));
  }
  return names;
}

std::string CheckName(const lang::CheckedModel& model, const std::string& name, NameRole role) {
  const int id = model.find(name);
  if (id >= 0 && Fits(model.symbols[id], model.symbol_name(id), role)) return "";
  const std::string suggestion = lang::DidYouMean(name, NamesFor(model, role));
  if (id < 0 || IsTranslatorName(name)) return "the listing has no variable " + name + suggestion;
  return name + " is " + WhatItIs(model.symbols[id]) +
         ", not a data value (PARAM, CONST, INCON or a name the listing never sets)" + suggestion;
}

}  // namespace intgrl::analysis
