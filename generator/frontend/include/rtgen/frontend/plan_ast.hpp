//===- plan_ast.hpp - Abstract syntax of the plan language ----*- C++ -*-===//
//
// The plan language of report RR-1441 §3.2.2 plus the error extension of §3.6.2.
// One PlanNode type with a kind tag keeps every pass a plain `switch` over the
// grammar; children are owned. Every node carries the source range of its text so
// that later passes (checks, translation, generated-code comments) can point back.
//
//   Kind         children                              extra
//   TaskRef      -                                     name (robot-task or compound)
//   Nothing      -
//   Seq, Par     plans (≥ 1)
//   Cond         [then, else]                          condition
//   Loop         [body]
//   AsLongAs     [plan, task, task...]
//   Until        [task, task...]                       condition
//   When         [reaction]                            condition
//   Whenever     [reaction]                            condition
//   Assoc        [plan, loop-or-rule...]
//   UntilR       [loop-or-rule...]                     condition
//   Block        -                                     name (precedence point)
//   Unblock      -                                     name (precedence point)
//   WeakError    [plan]
//   StrongError  [plan, processing...]
//   FatalError   [plan]
//   Cascade      [TaskRef...] (only as the whole body)
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_FRONTEND_PLAN_AST_H_
#define RTGEN_FRONTEND_PLAN_AST_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rtgen/support/source_manager.hpp"

namespace rtgen {

enum class PlanKind {
  TaskRef,
  Nothing,
  Seq,
  Par,
  Cond,
  Loop,
  AsLongAs,
  Until,
  When,
  Whenever,
  Assoc,
  UntilR,
  Block,
  Unblock,
  WeakError,
  StrongError,
  FatalError,
  Cascade,
};

/// The keyword of a construct as written in plans ("AS-LONG-AS"); "" for TaskRef.
std::string_view plan_keyword(PlanKind kind);

/// condition ::= NOT condition-name | condition-name | TRUE
struct Condition {
  bool is_true = false;  ///< the constant TRUE
  bool negated = false;  ///< NOT name
  std::string name;      ///< empty for TRUE
  SourceRange range;     ///< the whole condition text ("NOT x")
  SourceRange name_range;
};

/// What a TaskRef names, filled in by name resolution (check/resolve_names).
enum class RefKind { Unresolved, RobotTask, Compound };

struct PlanNode {
  PlanKind kind = PlanKind::Nothing;
  SourceRange range;             ///< from the keyword or name to the closing ')'
  std::string name;              ///< TaskRef, Block, Unblock
  SourceRange name_range;
  Condition condition;           ///< Cond, Until, When, Whenever, UntilR
  std::vector<std::unique_ptr<PlanNode>> children;
  RefKind ref = RefKind::Unresolved;  ///< TaskRef only

  bool has_condition() const;
};

using PlanNodePtr = std::unique_ptr<PlanNode>;

/// decl ::= PLAN compound-task : plan .  |  PRECED prec-point .
struct Declaration {
  enum class Kind { Plan, Preced };
  Kind kind = Kind::Plan;
  std::string name;
  SourceRange name_range;
  SourceRange range;
  PlanNodePtr body;  ///< Plan only
};

/// S ::= declarations body . END.
struct PlanFile {
  FileId file = kNoFile;
  std::vector<Declaration> declarations;
  PlanNodePtr body;  ///< a plan, or a Cascade node

  const Declaration* find_plan(std::string_view name) const;
  const Declaration* find_preced(std::string_view name) const;
};

/// Structural equality, ignoring source locations and resolution marks: what the
/// parse → print → parse round trip must preserve.
bool same_structure(const PlanNode& a, const PlanNode& b);
bool same_structure(const PlanFile& a, const PlanFile& b);

}  // namespace rtgen

#endif  // RTGEN_FRONTEND_PLAN_AST_H_
