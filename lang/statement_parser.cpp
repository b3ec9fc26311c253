// The statement parser: assignments, IF forms, GO TO (plain and computed), DO and CONTINUE.
//
// The card's text is squeezed first (blanks dropped, as FORTRAN does), so
// `GO TO 10` arrives as the name GOTO10 and `END IF` as ENDIF. A leading
// number is the FORTRAN statement label.
#include "lang/statement_parser.h"

#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include "lang/ast_util.h"

namespace intgrl::lang {
namespace {

bool IsGotoName(std::string_view name) {
  if (name.size() <= 4 || name.substr(0, 4) != "GOTO") return false;
  for (char c : name.substr(4)) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// Splits a leading statement label off the squeezed text.
std::size_t SplitLabel(const LocatedText& text, int& label) {
  std::size_t i = 0;
  while (i < text.text.size() && std::isdigit(static_cast<unsigned char>(text.text[i]))) ++i;
  if (i == 0 || i >= text.text.size() || !std::isalpha(static_cast<unsigned char>(text.text[i]))) {
    return 0;
  }
  label = std::stoi(text.text.substr(0, std::min<std::size_t>(i, 9)));
  return i;
}

// The index just after the parenthesis that closes the one at `open`.
std::size_t AfterClosingParen(const TokenCursor& cur, std::size_t open) {
  int depth = 0;
  for (std::size_t k = open; cur.peek(k).kind != TokenKind::End; ++k) {
    if (cur.peek(k).kind == TokenKind::LParen) ++depth;
    if (cur.peek(k).kind == TokenKind::RParen && --depth == 0) return k + 1;
  }
  return open;
}

// True when the tokens ahead form `targets =`: NAME { ',' NAME } '=', or an
// array element `NAME(subscript) =`.
bool LooksLikeAssignment(const TokenCursor& cur) {
  if (cur.peek().kind == TokenKind::Name && cur.peek(1).kind == TokenKind::LParen) {
    std::size_t after = AfterClosingParen(cur, 1);
    return after > 1 && cur.peek(after).kind == TokenKind::Equals;
  }
  std::size_t k = 0;
  while (cur.peek(k).kind == TokenKind::Name) {
    TokenKind after = cur.peek(k + 1).kind;
    if (after == TokenKind::Equals) return true;
    if (after != TokenKind::Comma) return false;
    k += 2;
  }
  return false;
}

// True for `DO 10 I=1,N`, which squeezes to the name DO10I, '=' and a list
// with a comma outside parentheses. Without that comma, `DO10I=1.5` is an
// assignment, as in FORTRAN.
// FORTRAN 77 also allows a comma after the label, `DO 10, I=1,N`: the name
// DO10, ',', the variable, '='.
bool LooksLikeDo(const TokenCursor& cur) {
  std::string_view name = cur.peek().text;
  if (cur.peek().kind != TokenKind::Name || !name.starts_with("DO")) return false;
  std::size_t i = 2;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i == 2) return false;
  std::size_t equals = 1;
  if (i == name.size()) {
    if (cur.peek(1).kind != TokenKind::Comma || cur.peek(2).kind != TokenKind::Name) return false;
    equals = 3;
  }
  if (cur.peek(equals).kind != TokenKind::Equals) return false;
  int depth = 0;
  for (std::size_t k = equals + 1; cur.peek(k).kind != TokenKind::End; ++k) {
    TokenKind kind = cur.peek(k).kind;
    if (kind == TokenKind::LParen) ++depth;
    if (kind == TokenKind::RParen) --depth;
    if (kind == TokenKind::Comma && depth == 0) return true;
  }
  return false;
}

StmtPtr NewStmt(StmtKind kind, SourceSpan span, const std::string& text) {
  auto s = std::make_unique<Stmt>();
  s->kind = kind;
  s->span = span;
  s->text = text;
  return s;
}

// assignment -> NAME { ',' NAME } '=' expr | NAME '(' expr { ',' expr } ')' '=' expr
// With more than one subscript (a FORTRAN subprogram's array, lang/fst/),
// the index is the element reference NAME(expr, ...) itself; the checker
// refuses it for the model's one-dimensional arrays.
StmtPtr ParseAssignment(TokenCursor& cur, SourceSpan span, const std::string& text) {
  StmtPtr s = NewStmt(StmtKind::Assign, span, text);
  if (cur.peek(1).kind == TokenKind::LParen) {
    const Token& name = cur.next();
    s->targets.push_back(Target{std::string(name.text), cur.span(name)});
    cur.next();
    s->index = ParseExpression(cur);
    if (cur.at(TokenKind::Comma)) {
      std::vector<ExprPtr> subscripts;
      subscripts.push_back(std::move(s->index));
      while (cur.accept(TokenKind::Comma)) subscripts.push_back(ParseExpression(cur));
      s->index = MakeCall(s->targets[0].name, std::move(subscripts), s->targets[0].span);
    }
    cur.expect(TokenKind::RParen, "')' after the subscript");
  } else {
    do {
      const Token& name = cur.next();
      s->targets.push_back(Target{std::string(name.text), cur.span(name)});
    } while (cur.accept(TokenKind::Comma));
  }
  cur.expect(TokenKind::Equals, "'='");
  s->value = ParseExpression(cur);
  if (cur.at(TokenKind::Error)) {
    cur.error(DiagCode::IllegalCharacter, "illegal character '" + std::string(cur.peek().text) + "'");
  } else if (!cur.at_end()) {
    cur.error(DiagCode::Syntax, "unexpected '" + std::string(cur.peek().text) + "' after the expression");
  }
  return s;
}

StmtPtr ParseSimpleStatement(TokenCursor& cur, SourceSpan span, const std::string& text,
                             bool has_label);

// do -> 'DO' label NAME '=' expr ',' expr [ ',' expr ]   (squeezed: DO10I = ...)
StmtPtr ParseDo(TokenCursor& cur, SourceSpan span, const std::string& text) {
  const Token& head = cur.next();
  std::string_view name = head.text;
  std::size_t i = 2;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  StmtPtr s = NewStmt(StmtKind::Do, span, text);
  s->goto_target = std::stoi(std::string(name.substr(2, std::min<std::size_t>(i - 2, 9))));
  s->target_span = cur.span(head);
  if (i < name.size()) {
    s->targets.push_back(Target{std::string(name.substr(i)), cur.span(head)});
  } else {  // DO 10, I = ...
    cur.next();
    const Token& variable = cur.next();
    s->targets.push_back(Target{std::string(variable.text), cur.span(variable)});
  }
  cur.expect(TokenKind::Equals, "'=' in the DO statement");
  s->args.push_back(ParseExpression(cur));
  cur.expect(TokenKind::Comma, "',' between the DO limits");
  s->args.push_back(ParseExpression(cur));
  if (cur.accept(TokenKind::Comma)) s->args.push_back(ParseExpression(cur));
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "unexpected text after the DO limits");
  return s;
}

// arithmetic-if -> 'IF' '(' expr ')' label ',' label ',' label   (after the condition)
StmtPtr ParseArithmeticIf(TokenCursor& cur, ExprPtr condition, SourceSpan span, const std::string& text) {
  StmtPtr s = NewStmt(StmtKind::ArithmeticIf, span, text);
  s->condition = std::move(condition);
  s->target_span = cur.span(cur.peek());
  for (int k = 0; k < 3; ++k) {
    if (k > 0 && !cur.expect(TokenKind::Comma, "',' between the statement numbers")) return s;
    const Token& t = cur.peek();
    if (t.kind != TokenKind::Integer) {
      cur.error(DiagCode::Syntax, "expected a statement number");
      return s;
    }
    s->labels.push_back(std::stoi(std::string(t.text.substr(0, 9))));
    cur.next();
  }
  if (!cur.at_end()) cur.error(DiagCode::Syntax, "unexpected text after the arithmetic IF");
  return s;
}

// logical-if -> 'IF' '(' expr ')' simple-statement
StmtPtr ParseLogicalIf(TokenCursor& cur, ExprPtr condition, SourceSpan span, const std::string& text) {
  StmtPtr s = NewStmt(StmtKind::LogicalIf, span, text);
  s->condition = std::move(condition);
  SourceSpan inner_span = cur.span(cur.peek());
  if (cur.peek().kind == TokenKind::Name && cur.peek().text == "IF") {
    cur.error(DiagCode::Syntax, "a logical IF cannot control another IF");
    return s;
  }
  StmtPtr inner = ParseSimpleStatement(cur, inner_span, text, false);
  if (inner) s->body.push_back(std::move(inner));
  return s;
}

// CALL RERUN: the statement `ZZRERN = 1` (lang::kRerunFlag), which the run
// control reads after TERMINAL (csmp-language.md 2.7).
StmtPtr ParseCallRerun(TokenCursor& cur, SourceSpan span, const std::string& text) {
  const Token& t = cur.next();
  if (!cur.at_end()) {
    cur.error(DiagCode::Syntax, "CALL RERUN takes no arguments");
    return nullptr;
  }
  StmtPtr s = NewStmt(StmtKind::Assign, span, text);
  s->targets.push_back(Target{kRerunFlag, cur.span(t)});
  s->value = std::make_unique<Expr>();
  s->value->kind = ExprKind::Number;
  s->value->span = cur.span(t);
  s->value->number = 1.0;
  return s;
}

// CALL DEBUG(N, T): the statement `ZZDEBG = DEBUG(N, T)` (lang::kDebugFlag),
// a call of the DEBUG block, which copies every slot where it stands
// (csmp-language.md 6.3; stdlib/blocks.def).
StmtPtr ParseCallDebug(TokenCursor& cur, SourceSpan span, const std::string& text) {
  const Token& t = cur.next();
  auto call = std::make_unique<Expr>();
  call->kind = ExprKind::Call;
  call->name = "DEBUG";
  if (!cur.expect(TokenKind::LParen, "'(' after CALL DEBUG: CALL DEBUG(N, T)")) return nullptr;
  call->args.push_back(ParseExpression(cur));
  if (!cur.expect(TokenKind::Comma, "',' between N and T: CALL DEBUG(N, T)")) return nullptr;
  call->args.push_back(ParseExpression(cur));
  std::size_t end = cur.peek().end();
  if (!cur.expect(TokenKind::RParen, "')' after CALL DEBUG(N, T")) return nullptr;
  if (!cur.at_end()) {
    cur.error(DiagCode::Syntax, "unexpected text after CALL DEBUG(N, T)");
    return nullptr;
  }
  call->span = cur.span(t.offset, end);
  StmtPtr s = NewStmt(StmtKind::Assign, span, text);
  s->targets.push_back(Target{kDebugFlag, cur.span(t)});
  s->value = std::move(call);
  return s;
}

// CALL NAME(A, B): a user SUBROUTINE's CALL (IsUserCall), which
// the FORTRAN after STOP replaces (lang/fst/csmp_subprograms.h); the
// checker refuses one left standing (E1009). Its arguments are names.
StmtPtr ParseUserCall(TokenCursor& cur, SourceSpan span, const std::string& text) {
  const Token& t = cur.next();
  StmtPtr s = NewStmt(StmtKind::Procedure, span, text);
  s->block_name = std::string(t.text.substr(4));
  if (cur.accept(TokenKind::LParen)) {
    do {
      const Token& a = cur.peek();
      if (a.kind != TokenKind::Name || (cur.peek(1).kind != TokenKind::Comma && cur.peek(1).kind != TokenKind::RParen)) {
        cur.error(DiagCode::Unsupported, "intgrl passes only variable and array names to subroutines");
        return nullptr;
      }
      cur.next();
      s->inputs.push_back(Target{std::string(a.text), cur.span(a)});
    } while (cur.accept(TokenKind::Comma));
    if (!cur.expect(TokenKind::RParen, "')' after the arguments")) return nullptr;
  }
  if (!cur.at_end()) {
    cur.error(DiagCode::Syntax, "unexpected text after CALL " + s->block_name + "(...)");
    return nullptr;
  }
  return s;
}

// CALL name[(args)]: RERUN and DEBUG are intgrl's; any other a user's.
StmtPtr ParseCall(TokenCursor& cur, SourceSpan span, const std::string& text) {
  const std::string_view name = cur.peek().text.substr(4);
  if (name == "RERUN") return ParseCallRerun(cur, span, text);
  if (name == "DEBUG") return ParseCallDebug(cur, span, text);
  return ParseUserCall(cur, span, text);
}

// computed-goto -> 'GOTO' '(' label { ',' label } ')' [ ',' ] expr: to the
// k-th label when the expression is k, else on to the next statement. It
// becomes a block IF of GO TOs: IF (e .EQ. 1) GO TO l1, ELSE IF (e .EQ. 2) ...
StmtPtr ParseComputedGoto(TokenCursor& cur, SourceSpan span, const std::string& text) {
  cur.next();  // GOTO
  cur.next();  // (
  std::vector<std::pair<int, SourceSpan>> labels;
  do {
    const Token& t = cur.peek();
    if (t.kind != TokenKind::Integer) {
      cur.error(DiagCode::Syntax, "expected a statement number in the computed GO TO");
      return nullptr;
    }
    labels.emplace_back(std::stoi(std::string(t.text.substr(0, 9))), cur.span(t));
    cur.next();
  } while (cur.accept(TokenKind::Comma));
  if (!cur.expect(TokenKind::RParen, "')' after the statement numbers")) return nullptr;
  cur.accept(TokenKind::Comma);
  ExprPtr index = ParseExpression(cur);
  if (!cur.at_end()) {
    cur.error(DiagCode::Syntax, "unexpected text after the computed GO TO");
    return nullptr;
  }
  StmtPtr s = NewStmt(StmtKind::BlockIf, span, text);
  for (std::size_t k = 0; k < labels.size(); ++k) {
    const auto& [label, label_span] = labels[k];
    IfBranch branch;
    branch.condition =
        MakeBinary(TokenKind::Eq, CloneExpr(*index), MakeNumber(static_cast<double>(k + 1), label_span));
    branch.span = label_span;
    StmtPtr jump = NewStmt(StmtKind::Goto, span, text);
    jump->goto_target = label;
    jump->target_span = label_span;
    branch.body.push_back(std::move(jump));
    s->branches.push_back(std::move(branch));
  }
  return s;
}

// simple-statement -> assignment | 'GOTO' label | computed-goto | 'CONTINUE'
StmtPtr ParseSimpleStatement(TokenCursor& cur, SourceSpan span, const std::string& text,
                             bool has_label) {
  const Token& t = cur.peek();
  if (t.kind == TokenKind::Name && t.text == "GOTO" && cur.peek(1).kind == TokenKind::LParen &&
      !LooksLikeAssignment(cur)) {
    return ParseComputedGoto(cur, span, text);
  }
  if (t.kind == TokenKind::Name && IsGotoName(t.text)) {
    StmtPtr s = NewStmt(StmtKind::Goto, span, text);
    s->goto_target = std::stoi(std::string(t.text.substr(4, 9)));
    s->target_span = cur.span(t);
    cur.next();
    if (!cur.at_end()) cur.error(DiagCode::Syntax, "unexpected text after GO TO");
    return s;
  }
  if (t.kind == TokenKind::Name && t.text == "CONTINUE" && cur.peek(1).kind == TokenKind::End) {
    if (!has_label) {
      cur.error(DiagCode::Unsupported,
                "CONTINUE without a statement number is the CSMP run-continuation card, "
                "which is not supported yet");
      return nullptr;
    }
    cur.next();
    return NewStmt(StmtKind::Continue, span, text);
  }
  if (LooksLikeDo(cur)) return ParseDo(cur, span, text);
  if (LooksLikeAssignment(cur)) return ParseAssignment(cur, span, text);
  if (t.kind == TokenKind::Name && t.text.starts_with("CALL")) return ParseCall(cur, span, text);
  cur.error(DiagCode::UnknownStatement, "this is not a statement intgrl knows");
  return nullptr;
}

}  // namespace

ParsedStatement ParseStatementCard(const Card& card, DiagnosticSink& diags) {
  ParsedStatement out;
  LocatedText squeezed = card.Squeezed();
  std::size_t body = SplitLabel(squeezed, out.label);
  std::string text = squeezed.text;
  TokenCursor cur(squeezed.substr(body), diags);
  out.span = cur.span(cur.peek());
  const Token& first = cur.peek();

  if (first.kind == TokenKind::Name && first.text == "IF" && cur.peek(1).kind == TokenKind::LParen) {
    cur.next();
    cur.next();
    ExprPtr condition = ParseExpression(cur);
    cur.expect(TokenKind::RParen, "')' after the IF condition");
    if (cur.peek().kind == TokenKind::Name && cur.peek().text == "THEN" &&
        cur.peek(1).kind == TokenKind::End) {
      out.kind = ParsedStatement::Kind::IfThen;
      out.condition = std::move(condition);
    } else if (cur.peek().kind == TokenKind::Integer) {
      out.kind = ParsedStatement::Kind::Statement;
      out.stmt = ParseArithmeticIf(cur, std::move(condition), out.span, text);
    } else {
      out.kind = ParsedStatement::Kind::Statement;
      out.stmt = ParseLogicalIf(cur, std::move(condition), out.span, text);
    }
  } else if (first.kind == TokenKind::Name && first.text == "ELSEIF" &&
             cur.peek(1).kind == TokenKind::LParen) {
    cur.next();
    cur.next();
    out.condition = ParseExpression(cur);
    cur.expect(TokenKind::RParen, "')' after the ELSE IF condition");
    if (!(cur.peek().kind == TokenKind::Name && cur.peek().text == "THEN")) {
      cur.error(DiagCode::Syntax, "expected THEN after ELSE IF (...)");
    } else {
      cur.next();
      if (!cur.at_end()) cur.error(DiagCode::Syntax, "unexpected text after THEN");
    }
    out.kind = ParsedStatement::Kind::ElseIf;
  } else if (first.kind == TokenKind::Name && first.text == "ELSE" &&
             cur.peek(1).kind == TokenKind::End) {
    out.kind = ParsedStatement::Kind::Else;
  } else if (first.kind == TokenKind::Name && first.text == "ENDIF" &&
             cur.peek(1).kind == TokenKind::End) {
    out.kind = ParsedStatement::Kind::EndIf;
  } else {
    out.stmt = ParseSimpleStatement(cur, out.span, text, out.label != 0);
    out.kind = out.stmt ? ParsedStatement::Kind::Statement : ParsedStatement::Kind::Invalid;
  }
  if (cur.failed()) {
    out.kind = ParsedStatement::Kind::Invalid;
    out.stmt.reset();
  }
  if (out.stmt) out.stmt->label = out.label;
  return out;
}

bool IsUserCall(const Stmt& s) {
  return s.kind == StmtKind::Procedure && s.targets.empty() && s.text.starts_with("CALL");
}

}  // namespace intgrl::lang
