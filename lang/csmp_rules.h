// The limits of CSMP's own translator that a listing must keep, with their
// message numbers (csmp-language.md 2.6, 3). They are rules of the language,
// not limits of intgrl (those are in lang/limits.h).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace intgrl::lang {

// Message 121: a number in a MACRO argument or an INTGRL initial condition
// has at most 12 characters.
inline constexpr std::size_t kMaxLiteralLength = 12;

// Message 138: a symbolic name has at most 6 characters. Checked in CSMP III
// decks only: no DSL/VS text was found, and its ACSL relatives allow longer
// names (csmp-language.md 9).
inline constexpr std::size_t kMaxNameLength = 6;

// Message 140: a structure statement has at most 8 continuation cards, a
// MACRO label (its MACRO card) at most 3.
inline constexpr int kMaxStatementContinuations = 8;
inline constexpr int kMaxMacroLabelContinuations = 3;

// The system variables by their own names, in runtime::SystemSlot order
// (csmp-language.md 2.6). RENAME gives them other names (lang/sema.h).
inline constexpr std::array<const char*, 8> kSystemNames = {"TIME",   "DELT",  "DELMIN", "DELMAX",
                                                            "FINTIM", "PRDEL", "OUTDEL", "KEEP"};
enum class SystemName { Time, Delt, Delmin, Delmax, Fintim, Prdel, Outdel, Keep };

// The index in kSystemNames of a system variable's own name, or -1.
inline int SystemNameIndex(std::string_view name) {
  for (std::size_t k = 0; k < kSystemNames.size(); ++k) {
    if (name == kSystemNames[k]) return static_cast<int>(k);
  }
  return -1;
}

// One of kSystemNames (the names before any RENAME).
inline bool IsSystemName(std::string_view name) { return SystemNameIndex(name) >= 0; }

// The names a listing knows the system variables by, in kSystemNames order:
// their own, or what a RENAME card made of them. Every heading, TIMER card,
// --set and message uses these.
using SystemNames = std::array<std::string, kSystemNames.size()>;

inline SystemNames OwnSystemNames() {
  SystemNames names;
  for (std::size_t k = 0; k < kSystemNames.size(); ++k) names[k] = kSystemNames[k];
  return names;
}

inline const std::string& NameOf(const SystemNames& names, SystemName n) {
  return names[static_cast<std::size_t>(n)];
}

// The system variable `name` is a name of, under `names`, or -1.
inline int SystemNameIndex(const SystemNames& names, std::string_view name) {
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (name == names[k]) return static_cast<int>(k);
  }
  return -1;
}

}  // namespace intgrl::lang
