//===- plan_lexer.hpp - Tokens of the plan language -----------*- C++ -*-===//
//
// Words are keywords (upper case, hyphenated as in the report: AS-LONG-AS,
// UNTIL-R, WEAK-ERROR) or names ([A-Za-z_][A-Za-z0-9_]*). `%...%` is a comment.
// Punctuation: ( ) , : .  Lexical errors are reported to the DiagEngine and the
// offending character is skipped, so the parser always sees a token stream that
// ends with Eof.
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_FRONTEND_PLAN_LEXER_H_
#define RTGEN_FRONTEND_PLAN_LEXER_H_

#include <string>
#include <string_view>
#include <vector>

#include "rtgen/support/diagnostics.hpp"
#include "rtgen/support/source_manager.hpp"

namespace rtgen {

enum class TokenKind {
  Name,
  LParen,
  RParen,
  Comma,
  Colon,
  Dot,
  // keywords
  KwPlan,
  KwPreced,
  KwCascade,
  KwNothing,
  KwSeq,
  KwPar,
  KwCond,
  KwLoop,
  KwAsLongAs,
  KwUntil,
  KwUntilR,
  KwWhen,
  KwWhenever,
  KwAssoc,
  KwBlock,
  KwUnblock,
  KwNot,
  KwTrue,
  KwEnd,
  KwWeakError,
  KwStrongError,
  KwFatalError,
  Eof,
};

struct Token {
  TokenKind kind = TokenKind::Eof;
  std::string_view text;
  SourceRange range;
};

/// How a token is named in messages: "'SEQ'", "name 'foo'", "end of file".
std::string describe(const Token& token);
/// How a token kind is named in "expected ..." messages.
std::string_view token_kind_name(TokenKind kind);

/// True when `word` is a keyword of the language ("AS-LONG-AS", "SEQ" ...).
bool is_keyword(std::string_view word);

/// Splits a whole plan file into tokens (the last one is Eof).
std::vector<Token> lex_plan(const SourceManager& sources, FileId file, DiagEngine& diags);

}  // namespace rtgen

#endif  // RTGEN_FRONTEND_PLAN_LEXER_H_
