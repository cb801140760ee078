//===- check_precedence.cpp - Precedence points can be passed -------------===//
//
// BLOCK(p) waits for an UNBLOCK(p) in a parallel branch (report §3.4.3):
//   - a point blocked but never unblocked stops its branch forever: error;
//   - a BLOCK(p) that must end before the only UNBLOCK(p) can run (the UNBLOCK
//     comes after it in sequence) is a deadlock: error;
//   - a point unblocked but never blocked, or declared and never used, does
//     nothing: warning.
//
//===----------------------------------------------------------------------===//
#include <map>

#include "rtgen/check/plan_checks.hpp"

namespace rtgen {
namespace {

struct PointUses {
  std::vector<const PlanNode*> blocks;
  std::vector<const PlanNode*> unblocks;
};

void collect(const PlanNode& node, std::map<std::string, PointUses>& uses) {
  if (node.kind == PlanKind::Block) uses[node.name].blocks.push_back(&node);
  if (node.kind == PlanKind::Unblock) uses[node.name].unblocks.push_back(&node);
  for (const PlanNodePtr& child : node.children) collect(*child, uses);
}

}  // namespace

bool check_precedence(const PlanFile& plan, const ExpandedPlan& expanded, DiagEngine& diags) {
  std::map<std::string, PointUses> uses;
  for (const Declaration& decl : plan.declarations) {
    if (decl.body) collect(*decl.body, uses);
  }
  if (plan.body) collect(*plan.body, uses);

  bool ok = true;
  for (const Declaration& decl : plan.declarations) {
    if (decl.kind != Declaration::Kind::Preced) continue;
    const PointUses& point = uses[decl.name];
    if (point.blocks.empty() && point.unblocks.empty()) {
      diags.warning("unused-precedence", decl.name_range, "precedence point '" + decl.name + "' is never used");
    } else if (point.unblocks.empty()) {
      Diagnostic& diag = diags.error("never-unblocked", point.blocks.front()->range,
                                     "precedence point '" + decl.name +
                                         "' is blocked but never unblocked: this branch would wait forever");
      diag.notes.push_back({decl.name_range, "add UNBLOCK(" + decl.name + ") in a parallel branch"});
      ok = false;
    } else if (point.blocks.empty()) {
      diags.warning("never-blocked", point.unblocks.front()->range,
                    "precedence point '" + decl.name + "' is unblocked but never blocked: UNBLOCK has no effect");
    }
  }

  // A BLOCK that precedes the only UNBLOCK of its point in every execution.
  std::map<std::string, std::vector<std::int32_t>> blocks;
  std::map<std::string, std::vector<std::int32_t>> unblocks;
  for (std::size_t i = 0; i < expanded.instances().size(); ++i) {
    const PlanNode& node = *expanded.instances()[i].node;
    if (node.kind == PlanKind::Block) blocks[node.name].push_back(static_cast<std::int32_t>(i));
    if (node.kind == PlanKind::Unblock) unblocks[node.name].push_back(static_cast<std::int32_t>(i));
  }
  for (const auto& [point, unblock_sites] : unblocks) {
    if (unblock_sites.size() != 1) continue;
    for (std::int32_t block : blocks[point]) {
      if (!expanded.must_end_before(block, unblock_sites.front())) continue;
      Diagnostic& diag = diags.error("precedence-deadlock", expanded.at(block).node->range,
                                     "deadlock: BLOCK(" + point + ") waits for UNBLOCK(" + point +
                                         "), which can only run after it");
      diag.notes.push_back({expanded.at(unblock_sites.front()).node->range, "the only UNBLOCK(" + point + ") is here"});
      ok = false;
    }
  }
  return ok;
}

}  // namespace rtgen
