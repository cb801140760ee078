//===- plan_lexer.cpp - Tokens of the plan language -----------------------===//
#include "plan_lexer.hpp"

#include <array>
#include <cstdio>
#include <utility>

namespace rtgen {
namespace {

constexpr std::array<std::pair<std::string_view, TokenKind>, 22> kKeywords = {{
    {"PLAN", TokenKind::KwPlan},
    {"PRECED", TokenKind::KwPreced},
    {"CASCADE", TokenKind::KwCascade},
    {"NOTHING", TokenKind::KwNothing},
    {"SEQ", TokenKind::KwSeq},
    {"PAR", TokenKind::KwPar},
    {"COND", TokenKind::KwCond},
    {"LOOP", TokenKind::KwLoop},
    {"AS-LONG-AS", TokenKind::KwAsLongAs},
    {"UNTIL", TokenKind::KwUntil},
    {"UNTIL-R", TokenKind::KwUntilR},
    {"WHEN", TokenKind::KwWhen},
    {"WHENEVER", TokenKind::KwWhenever},
    {"ASSOC", TokenKind::KwAssoc},
    {"BLOCK", TokenKind::KwBlock},
    {"UNBLOCK", TokenKind::KwUnblock},
    {"NOT", TokenKind::KwNot},
    {"TRUE", TokenKind::KwTrue},
    {"END", TokenKind::KwEnd},
    {"WEAK-ERROR", TokenKind::KwWeakError},
    {"STRONG-ERROR", TokenKind::KwStrongError},
    {"FATAL-ERROR", TokenKind::KwFatalError},
}};

bool is_name_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
}
bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

class Lexer {
public:
  Lexer(const SourceManager& sources, FileId file, DiagEngine& diags)
      : sources_(sources), file_(file), text_(sources.text(file)), diags_(diags) {}

  std::vector<Token> run() {
    std::vector<Token> tokens;
    while (true) {
      skip_space_and_comments();
      if (pos_ >= text_.size()) break;
      const char c = text_[pos_];
      if (is_name_start(c)) {
        tokens.push_back(lex_word());
      } else if (const TokenKind kind = punctuation(c); kind != TokenKind::Eof) {
        tokens.push_back(make(kind, pos_, pos_ + 1));
        ++pos_;
      } else {
        report_bad_char(c);
      }
    }
    tokens.push_back(make(TokenKind::Eof, text_.size(), text_.size()));
    return tokens;
  }

private:
  static TokenKind punctuation(char c) {
    switch (c) {
      case '(': return TokenKind::LParen;
      case ')': return TokenKind::RParen;
      case ',': return TokenKind::Comma;
      case ':': return TokenKind::Colon;
      case '.': return TokenKind::Dot;
      default: return TokenKind::Eof;
    }
  }

  Token make(TokenKind kind, std::size_t begin, std::size_t end) const {
    Token token;
    token.kind = kind;
    token.text = text_.substr(begin, end - begin);
    token.range = {sources_.loc_at(file_, static_cast<std::uint32_t>(begin)),
                   sources_.loc_at(file_, static_cast<std::uint32_t>(end))};
    return token;
  }

  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      if (is_space(text_[pos_])) {
        ++pos_;
      } else if (text_[pos_] == '%') {
        const std::size_t close = text_.find('%', pos_ + 1);
        if (close == std::string_view::npos) {
          const Token open = make(TokenKind::Eof, pos_, pos_ + 1);
          diags_.error("unterminated-comment", open.range,
                       "comment opened with '%' is never closed by a second '%'");
          pos_ = text_.size();
          return;
        }
        pos_ = close + 1;
      } else {
        return;
      }
    }
  }

  // A word extends over '-' followed by a letter, so that AS-LONG-AS is one token.
  Token lex_word() {
    const std::size_t begin = pos_;
    bool has_hyphen = false;
    while (pos_ < text_.size()) {
      if (is_name_char(text_[pos_])) {
        ++pos_;
      } else if (text_[pos_] == '-' && pos_ + 1 < text_.size() && is_name_start(text_[pos_ + 1])) {
        has_hyphen = true;
        ++pos_;
      } else {
        break;
      }
    }
    const std::string_view word = text_.substr(begin, pos_ - begin);
    for (const auto& [keyword, kind] : kKeywords) {
      if (word == keyword) return make(kind, begin, pos_);
    }
    Token token = make(TokenKind::Name, begin, pos_);
    if (has_hyphen) {
      diags_.error("bad-name", token.range,
                   "'" + std::string(word) +
                       "' is not a keyword, and names cannot contain '-' "
                       "(names are letters, digits and '_')");
    }
    return token;
  }

  // Reports the character at pos_ and moves past it (a whole UTF-8 sequence for
  // non-ASCII text, so one character gives one error).
  void report_bad_char(char c) {
    const std::size_t begin = pos_;
    const auto byte = static_cast<unsigned char>(c);
    std::string message;
    if (byte >= 0x80) {
      ++pos_;
      while (pos_ < text_.size() && (static_cast<unsigned char>(text_[pos_]) & 0xC0) == 0x80 && pos_ - begin < 4) ++pos_;
      message = "unexpected non-ASCII character (bytes";
      for (std::size_t i = begin; i < pos_; ++i) {
        char hex[8];
        std::snprintf(hex, sizeof hex, " 0x%02X", static_cast<unsigned char>(text_[i]));
        message += hex;
      }
      message += "); names are ASCII letters, digits and '_'";
    } else {
      ++pos_;
      if (byte >= 0x21 && byte < 0x7F) {
        message = std::string("unexpected character '") + c + "'";
      } else {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", byte);
        message = std::string("unexpected control character ") + hex;
      }
      if (c == ';') message += " (the plan language separates with ',' and ends declarations with '.')";
      if (c >= '0' && c <= '9') message += " (names start with a letter or '_')";
    }
    diags_.error("bad-character", make(TokenKind::Eof, begin, pos_).range, message);
  }

  const SourceManager& sources_;
  FileId file_;
  std::string_view text_;
  DiagEngine& diags_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string_view token_kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::Name: return "a name";
    case TokenKind::LParen: return "'('";
    case TokenKind::RParen: return "')'";
    case TokenKind::Comma: return "','";
    case TokenKind::Colon: return "':'";
    case TokenKind::Dot: return "'.'";
    case TokenKind::Eof: return "end of file";
    default: break;
  }
  for (const auto& [keyword, k] : kKeywords) {
    if (k == kind) return keyword;
  }
  return "token";
}

bool is_keyword(std::string_view word) {
  for (const auto& [keyword, kind] : kKeywords) {
    if (word == keyword) return true;
  }
  return false;
}

std::string describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::Name: return "name '" + std::string(token.text) + "'";
    case TokenKind::Eof: return "end of file";
    default: return "'" + std::string(token.text) + "'";
  }
}

std::vector<Token> lex_plan(const SourceManager& sources, FileId file, DiagEngine& diags) {
  return Lexer(sources, file, diags).run();
}

}  // namespace rtgen
