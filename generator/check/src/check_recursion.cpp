//===- check_recursion.cpp - Recursive PLANs and expansion size -----------===//
//
// A compound task is a macro (report §3.4.1), so a PLAN that uses itself, directly
// or through others, has no finite expansion: an error naming the cycle. Without
// cycles, the expansion is still bounded (PLAN A : SEQ(B, B). PLAN B : SEQ(C, C)…
// doubles at each level), because every later stage works on it.
//
//===----------------------------------------------------------------------===//
#include <algorithm>
#include <map>

#include "rtgen/check/plan_checks.hpp"

namespace rtgen {
namespace {

struct Use {
  std::size_t callee;
  const PlanNode* ref;
};

class RecursionChecker {
public:
  RecursionChecker(const PlanFile& plan, const PlanCheckOptions& options, DiagEngine& diags)
      : plan_(plan), options_(options), diags_(diags) {}

  bool run() {
    for (std::size_t i = 0; i < plan_.declarations.size(); ++i) {
      const Declaration& decl = plan_.declarations[i];
      if (decl.kind == Declaration::Kind::Plan) index_.emplace(decl.name, i);
    }
    uses_.resize(plan_.declarations.size());
    for (std::size_t i = 0; i < plan_.declarations.size(); ++i) {
      if (plan_.declarations[i].body) collect_uses(*plan_.declarations[i].body, uses_[i]);
    }
    if (!find_cycles()) return false;
    return check_expansion();
  }

private:
  void collect_uses(const PlanNode& node, std::vector<Use>& out) const {
    if (node.kind == PlanKind::TaskRef && node.ref == RefKind::Compound) {
      const auto it = index_.find(node.name);
      if (it != index_.end()) out.push_back({it->second, &node});
    }
    for (const PlanNodePtr& child : node.children) collect_uses(*child, out);
  }

  // Iterative depth-first search; `order_` receives the post-order.
  bool find_cycles() {
    enum class Mark { White, Grey, Black };
    std::vector<Mark> mark(plan_.declarations.size(), Mark::White);
    bool ok = true;
    for (std::size_t root = 0; root < plan_.declarations.size(); ++root) {
      if (mark[root] != Mark::White || plan_.declarations[root].kind != Declaration::Kind::Plan) continue;
      std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};
      mark[root] = Mark::Grey;
      while (!stack.empty()) {
        auto& [decl, next_use] = stack.back();
        if (next_use == uses_[decl].size()) {
          mark[decl] = Mark::Black;
          order_.push_back(decl);
          stack.pop_back();
          continue;
        }
        const Use use = uses_[decl][next_use++];
        if (mark[use.callee] == Mark::Grey) {
          report_cycle(stack, use);
          ok = false;
        } else if (mark[use.callee] == Mark::White) {
          mark[use.callee] = Mark::Grey;
          stack.emplace_back(use.callee, 0);
        }
      }
    }
    return ok;
  }

  void report_cycle(const std::vector<std::pair<std::size_t, std::size_t>>& stack, const Use& use) {
    std::string path;
    bool in_cycle = false;
    for (const auto& [decl, unused] : stack) {
      in_cycle = in_cycle || decl == use.callee;
      if (in_cycle) path += plan_.declarations[decl].name + " -> ";
    }
    path += plan_.declarations[use.callee].name;
    Diagnostic& diag = diags_.error("recursive-plan", use.ref->name_range,
                                    "recursive PLAN: " + path + " (a compound task is expanded in place, "
                                    "so it cannot use itself; use LOOP or WHENEVER to repeat)");
    diag.notes.push_back({plan_.declarations[use.callee].name_range,
                          "'" + plan_.declarations[use.callee].name + "' is declared here"});
  }

  struct Extent {
    std::size_t nodes = 0;
    std::size_t depth = 0;
  };

  Extent extent_of(const PlanNode& node, const std::vector<Extent>& declared) const {
    const std::size_t cap = options_.max_expanded_nodes + 1;
    Extent result{1, 1};
    if (node.kind == PlanKind::TaskRef && node.ref == RefKind::Compound) {
      const auto it = index_.find(node.name);
      if (it != index_.end()) {
        result.nodes = std::min(cap, 1 + declared[it->second].nodes);
        result.depth = 1 + declared[it->second].depth;
      }
      return result;
    }
    for (const PlanNodePtr& child : node.children) {
      const Extent sub = extent_of(*child, declared);
      result.nodes = std::min(cap, result.nodes + sub.nodes);
      result.depth = std::max(result.depth, 1 + sub.depth);
    }
    return result;
  }

  bool check_expansion() {
    std::vector<Extent> declared(plan_.declarations.size());
    for (std::size_t decl : order_) declared[decl] = extent_of(*plan_.declarations[decl].body, declared);
    if (!plan_.body) return true;
    const Extent body = extent_of(*plan_.body, declared);
    if (body.nodes > options_.max_expanded_nodes) {
      diags_.error("plan-too-large", plan_.body->range,
                   "with its compound tasks expanded, the plan has more than " +
                       std::to_string(options_.max_expanded_nodes) + " constructs");
      return false;
    }
    if (body.depth > options_.max_expanded_depth) {
      diags_.error("plan-too-large", plan_.body->range,
                   "with its compound tasks expanded, the plan nests " + std::to_string(body.depth) +
                       " levels deep (limit " + std::to_string(options_.max_expanded_depth) + ")");
      return false;
    }
    return true;
  }

  const PlanFile& plan_;
  const PlanCheckOptions& options_;
  DiagEngine& diags_;
  std::map<std::string, std::size_t> index_;
  std::vector<std::vector<Use>> uses_;
  std::vector<std::size_t> order_;
};

}  // namespace

bool check_recursion(const PlanFile& plan, const PlanCheckOptions& options, DiagEngine& diags) {
  return RecursionChecker(plan, options, diags).run();
}

}  // namespace rtgen
