// intgrl's limits: how big or how deep an input may be.
//
// CSMP III had fixed table sizes (csmp-language.md cites some, e.g. at most
// 10 FINISH conditions, message 123); intgrl's own limits are here so that
// input beyond them is a located diagnostic instead of undefined behaviour —
// a stack overflow in a recursive pass, memory exhaustion or a hang. Every
// limit is far above what a real deck needs (the thesis's largest listing has
// about 120 statements and expressions nested 6 deep) and low enough that the
// recursive passes (parser, sema, compiler, AST destructors) stay well inside
// an 8 MiB stack even under AddressSanitizer. docs/diagnostics.md lists each
// limit with the code that reports it.
#pragma once

#include <cstddef>

namespace intgrl::lang {

// Characters on one source line (E1023). A card has 80 columns; free-form
// listings run longer, but not to kilobytes.
constexpr std::size_t kMaxLineLength = 1024;

// Characters of one statement after its continuation cards are joined (E1023).
constexpr std::size_t kMaxStatementLength = 16384;

// Statements (cards) in a listing, including those macro expansion makes
// (E1025 for the listing, E1022 for expansion).
constexpr std::size_t kMaxStatements = 100000;

// Depth of an expression tree: parentheses, unary operators, function calls
// and chains of binary operators all count one level each (E1024). A chain
// A+B+C+... is as deep as it is long, so this also bounds the recursion of
// every pass that walks an expression.
constexpr int kMaxExpressionDepth = 200;

// Nesting of IF ... ENDIF blocks and DO loops in a procedural section (E1024).
constexpr int kMaxBlockNesting = 64;

// How deep macros may call macros; deeper is taken to be recursion (E1022).
constexpr int kMaxMacroDepth = 16;
// How many statements macro expansion may produce in all (E1022).
constexpr std::size_t kMaxExpandedStatements = 100000;

// Elements of one array (E1026). An array's length travels in the 32-bit
// aux operand of the Load and Store instructions (runtime/compile/code.h), so
// the bound is not the code's but the front end's: every element is a named
// variable (a symbol, a slot and their names). The same bound holds for what
// one card may name or fill through its ranges, C(1-500), and TABLE's
// repeat counts, 500*0. (E1026). Without it a short card would stand for
// billions of names or values.
constexpr std::size_t kMaxArrayElements = 1000000;

// Values one data card (PARAM, CONST, INCON) gives, through its repeat
// counts as well, PARAM K=(1.,500*2.) (E1011): a family of runs, not an
// array, so far fewer.
constexpr std::size_t kMaxDataValues = 65535;

// Elements of all arrays of a listing together, and the names and values of
// all its data, TABLE and output cards together (E1026). Each element costs
// the front end, the compiled program and the slot array about 260 bytes
// (measured: `intgrl check` of the heat equation of examples/heat with
// 100,000 cells, three arrays, peaks at 101 MB, against 22 MB for its 100
// cells), so this bounds what a listing can ask for to about 260 MB: one
// array of the largest size, or the heat equation's three arrays at 333,333
// cells.
constexpr std::size_t kMaxTotalArrayElements = 1000000;

}  // namespace intgrl::lang
