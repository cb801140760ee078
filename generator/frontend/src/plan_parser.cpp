//===- plan_parser.cpp - Parser of the plan language ----------------------===//
#include "rtgen/frontend/plan_parser.hpp"

#include <cctype>
#include <string>
#include <vector>

#include "plan_lexer.hpp"

namespace rtgen {
namespace {

/// Thrown only inside this file to unwind to parse_plan() after the first syntax
/// error has been reported; it never escapes.
struct SyntaxError {};

class Parser {
public:
  Parser(std::vector<Token> tokens, FileId file, DiagEngine& diags,
         const PlanParserOptions& options)
      : tokens_(std::move(tokens)), file_(file), diags_(diags), options_(options) {}

  PlanFile parse_file() {
    PlanFile result;
    result.file = file_;
    while (at(TokenKind::KwPlan) || at(TokenKind::KwPreced)) {
      result.declarations.push_back(parse_declaration());
    }
    if (at(TokenKind::Eof)) {
      fail(peek(), "expected the body of the application (a plan or CASCADE) and '. END.'");
    }
    result.body = at(TokenKind::KwCascade) ? parse_cascade() : parse_plan_node();
    expect(TokenKind::Dot, "to end the body of the application (the file ends with '. END.')");
    expect(TokenKind::KwEnd, "after the body: the file ends with '. END.'");
    expect(TokenKind::Dot, "after END");
    if (!at(TokenKind::Eof)) {
      diags_.warning("text-after-end", peek().range,
                     "text after 'END.' is ignored");
    }
    return result;
  }

private:
  const Token& peek() const { return tokens_[pos_]; }
  bool at(TokenKind kind) const { return peek().kind == kind; }
  const Token& advance() {
    const Token& token = tokens_[pos_];
    if (token.kind != TokenKind::Eof) ++pos_;
    return token;
  }
  const Token& previous() const { return tokens_[pos_ == 0 ? 0 : pos_ - 1]; }

  [[noreturn]] void fail(const Token& token, const std::string& message) {
    diags_.error("syntax", token.range, message);
    throw SyntaxError{};
  }

  const Token& expect(TokenKind kind, const std::string& context) {
    if (!at(kind)) {
      fail(peek(), "expected " + std::string(token_kind_name(kind)) + " " + context +
                       ", found " + describe(peek()));
    }
    return advance();
  }

  SourceRange span_from(const Token& first) const {
    return {first.range.begin, previous().range.end};
  }

  Declaration parse_declaration() {
    const Token& keyword = advance();
    Declaration decl;
    const Token& name = expect(TokenKind::Name,
                               keyword.kind == TokenKind::KwPlan ? "after PLAN (the compound task)"
                                                                 : "after PRECED (the precedence point)");
    decl.name = std::string(name.text);
    decl.name_range = name.range;
    if (keyword.kind == TokenKind::KwPlan) {
      decl.kind = Declaration::Kind::Plan;
      expect(TokenKind::Colon, "after the compound task name ('PLAN name : plan .')");
      decl.body = parse_plan_node();
    } else {
      decl.kind = Declaration::Kind::Preced;
    }
    expect(TokenKind::Dot, "to end the declaration");
    decl.range = span_from(keyword);
    return decl;
  }

  PlanNodePtr make_node(PlanKind kind, const Token& first) {
    auto node = std::make_unique<PlanNode>();
    node->kind = kind;
    node->range = first.range;
    return node;
  }

  void finish(PlanNode& node, const Token& first) { node.range = span_from(first); }

  struct DepthGuard {
    Parser& parser;
    DepthGuard(Parser& p, const Token& at) : parser(p) {
      if (++parser.depth_ > parser.options_.max_nesting) {
        parser.fail(at, "plan nested more than " + std::to_string(parser.options_.max_nesting) +
                            " levels deep");
      }
    }
    ~DepthGuard() { --parser.depth_; }
  };

  PlanNodePtr parse_cascade() {
    const Token& first = advance();
    PlanNodePtr node = make_node(PlanKind::Cascade, first);
    expect(TokenKind::LParen, "after CASCADE");
    do {
      node->children.push_back(parse_plan_node());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen, "to close CASCADE(");
    finish(*node, first);
    return node;
  }

  bool accept(TokenKind kind) {
    if (!at(kind)) return false;
    advance();
    return true;
  }

  PlanNodePtr parse_name_ref(const Token& name) {
    if (at(TokenKind::LParen)) reject_call_of_name(name);
    PlanNodePtr node = make_node(PlanKind::TaskRef, name);
    node->name = std::string(name.text);
    node->name_range = name.range;
    return node;
  }

  // `Seq(a, b)` or `grasp(p)`: names take no arguments; keywords are upper case.
  [[noreturn]] void reject_call_of_name(const Token& name) {
    std::string upper(name.text);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string message = "'" + std::string(name.text) + "' is a name and takes no arguments";
    if (is_keyword(upper)) message += " (keywords are upper case: did you mean '" + upper + "'?)";
    fail(peek(), message);
  }

  PlanNodePtr parse_plan_node() {
    const Token& first = peek();
    DepthGuard guard(*this, first);
    switch (first.kind) {
      case TokenKind::Name: return parse_name_ref(advance());
      case TokenKind::KwNothing: advance(); return make_node(PlanKind::Nothing, first);
      case TokenKind::KwSeq: return parse_plan_list(PlanKind::Seq);
      case TokenKind::KwPar: return parse_plan_list(PlanKind::Par);
      case TokenKind::KwCond: return parse_cond();
      case TokenKind::KwAsLongAs: return parse_as_long_as();
      case TokenKind::KwUntil: return parse_until();
      case TokenKind::KwLoop:
      case TokenKind::KwWhen:
      case TokenKind::KwWhenever: return parse_loop_or_rule();
      case TokenKind::KwAssoc: return parse_assoc();
      case TokenKind::KwUntilR: return parse_until_r();
      case TokenKind::KwBlock: return parse_precedence(PlanKind::Block);
      case TokenKind::KwUnblock: return parse_precedence(PlanKind::Unblock);
      case TokenKind::KwWeakError: return parse_single(PlanKind::WeakError);
      case TokenKind::KwFatalError: return parse_single(PlanKind::FatalError);
      case TokenKind::KwStrongError: return parse_plan_list(PlanKind::StrongError);
      case TokenKind::KwCascade:
        fail(first, "CASCADE can only be the whole body of the application");
      case TokenKind::KwNot:
      case TokenKind::KwTrue:
        fail(first, describe(first) + " is a condition; a plan is expected here");
      default:
        fail(first, "expected a plan (a task, a compound task, NOTHING or a construct such as "
                    "SEQ(...)), found " + describe(first));
    }
  }

  PlanNodePtr parse_plan_list(PlanKind kind) {
    const Token& first = advance();
    PlanNodePtr node = make_node(kind, first);
    const std::string keyword(plan_keyword(kind));
    expect(TokenKind::LParen, "after " + keyword);
    do {
      node->children.push_back(parse_plan_node());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen, "to close " + keyword + "(");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_single(PlanKind kind) {
    const Token& first = advance();
    PlanNodePtr node = make_node(kind, first);
    const std::string keyword(plan_keyword(kind));
    expect(TokenKind::LParen, "after " + keyword);
    node->children.push_back(parse_plan_node());
    expect(TokenKind::RParen, "to close " + keyword + "( (it takes one plan)");
    finish(*node, first);
    return node;
  }

  Condition parse_condition() {
    const Token& first = peek();
    Condition condition;
    if (accept(TokenKind::KwTrue)) {
      condition.is_true = true;
      condition.range = first.range;
      return condition;
    }
    if (accept(TokenKind::KwNot)) {
      condition.negated = true;
      if (at(TokenKind::KwTrue)) fail(peek(), "NOT applies to a condition name, not to TRUE");
    }
    const Token& name = expect(TokenKind::Name, condition.negated ? "after NOT (a condition name)"
                                                                  : "(a condition: name, NOT name or TRUE)");
    condition.name = std::string(name.text);
    condition.name_range = name.range;
    condition.range = span_from(first);
    return condition;
  }

  PlanNodePtr parse_task() {
    const Token& first = peek();
    if (!at(TokenKind::Name)) {
      fail(first, "expected a robot-task name, found " + describe(first) +
                      " (AS-LONG-AS and UNTIL take robot-tasks, not plans)");
    }
    return parse_name_ref(advance());
  }

  PlanNodePtr parse_cond() {
    const Token& first = advance();
    PlanNodePtr node = make_node(PlanKind::Cond, first);
    expect(TokenKind::LParen, "after COND");
    node->condition = parse_condition();
    expect(TokenKind::Comma, "after the condition of COND");
    node->children.push_back(parse_plan_node());
    expect(TokenKind::Comma, "after the first plan of COND (COND takes a condition and two plans)");
    node->children.push_back(parse_plan_node());
    expect(TokenKind::RParen, "to close COND( (it takes a condition and two plans)");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_as_long_as() {
    const Token& first = advance();
    PlanNodePtr node = make_node(PlanKind::AsLongAs, first);
    expect(TokenKind::LParen, "after AS-LONG-AS");
    node->children.push_back(parse_plan_node());
    expect(TokenKind::Comma, "after the plan of AS-LONG-AS (it needs at least one task)");
    do {
      node->children.push_back(parse_task());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen, "to close AS-LONG-AS(");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_until() {
    const Token& first = advance();
    PlanNodePtr node = make_node(PlanKind::Until, first);
    expect(TokenKind::LParen, "after UNTIL");
    node->condition = parse_condition();
    expect(TokenKind::Comma, "after the condition of UNTIL (it needs at least one task)");
    do {
      node->children.push_back(parse_task());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen, "to close UNTIL(");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_loop_or_rule() {
    const Token& first = peek();
    DepthGuard guard(*this, first);
    if (at(TokenKind::KwLoop)) return parse_single(PlanKind::Loop);
    if (!at(TokenKind::KwWhen) && !at(TokenKind::KwWhenever)) {
      fail(first, "expected LOOP, WHEN or WHENEVER (ASSOC and UNTIL-R associate loops or rules), "
                  "found " + describe(first));
    }
    const PlanKind kind = at(TokenKind::KwWhen) ? PlanKind::When : PlanKind::Whenever;
    const std::string keyword(plan_keyword(kind));
    advance();
    PlanNodePtr node = make_node(kind, first);
    expect(TokenKind::LParen, "after " + keyword);
    node->condition = parse_condition();
    expect(TokenKind::Comma, "after the condition of " + keyword + " (it takes a condition and a plan)");
    node->children.push_back(parse_plan_node());
    expect(TokenKind::RParen, "to close " + keyword + "( (it takes a condition and a plan)");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_assoc() {
    const Token& first = advance();
    PlanNodePtr node = make_node(PlanKind::Assoc, first);
    expect(TokenKind::LParen, "after ASSOC");
    node->children.push_back(parse_plan_node());
    expect(TokenKind::Comma, "after the plan of ASSOC (it needs at least one loop or rule)");
    do {
      node->children.push_back(parse_loop_or_rule());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen, "to close ASSOC(");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_until_r() {
    const Token& first = advance();
    PlanNodePtr node = make_node(PlanKind::UntilR, first);
    expect(TokenKind::LParen, "after UNTIL-R");
    node->condition = parse_condition();
    expect(TokenKind::Comma, "after the condition of UNTIL-R (it needs at least one loop or rule)");
    do {
      node->children.push_back(parse_loop_or_rule());
    } while (accept(TokenKind::Comma));
    expect(TokenKind::RParen, "to close UNTIL-R(");
    finish(*node, first);
    return node;
  }

  PlanNodePtr parse_precedence(PlanKind kind) {
    const Token& first = advance();
    PlanNodePtr node = make_node(kind, first);
    const std::string keyword(plan_keyword(kind));
    expect(TokenKind::LParen, "after " + keyword);
    const Token& name = expect(TokenKind::Name, "(a precedence point declared with PRECED)");
    node->name = std::string(name.text);
    node->name_range = name.range;
    expect(TokenKind::RParen, "to close " + keyword + "( (it takes one precedence point)");
    finish(*node, first);
    return node;
  }

  std::vector<Token> tokens_;
  FileId file_;
  DiagEngine& diags_;
  const PlanParserOptions& options_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
};

}  // namespace

std::optional<PlanFile> parse_plan(const SourceManager& sources, FileId file, DiagEngine& diags,
                                   const PlanParserOptions& options) {
  const std::size_t errors_before = diags.error_count();
  std::vector<Token> tokens = lex_plan(sources, file, diags);
  if (diags.error_count() > errors_before) return std::nullopt;
  Parser parser(std::move(tokens), file, diags, options);
  try {
    return parser.parse_file();
  } catch (const SyntaxError&) {
    return std::nullopt;
  }
}

}  // namespace rtgen
