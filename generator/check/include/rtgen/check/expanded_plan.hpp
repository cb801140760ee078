//===- expanded_plan.hpp - The body with compound tasks expanded -*- C++ -*-===//
//
// The plan that actually runs: the body of the application with every compound
// task replaced by its PLAN (report §3.4.1: "the occurrence of the compound task
// is replaced by the corresponding declared plan"). Each occurrence of a node is
// an instance; a compound TaskRef instance keeps one child, the instance of its
// body, so diagnostics can say which compound a task came from.
//
// On top of the tree, a happens-before graph over the entry and exit events of
// instances answers "must a end before b starts?": sequence order, nesting, and
// precedence points that are unblocked at exactly one place outside any loop.
//
// Requires resolved names and an acyclic PLAN graph (check_recursion).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CHECK_EXPANDED_PLAN_H_
#define RTGEN_CHECK_EXPANDED_PLAN_H_

#include <cstdint>
#include <vector>

#include "rtgen/frontend/plan_ast.hpp"

namespace rtgen {

struct PlanInstance {
  const PlanNode* node = nullptr;
  std::int32_t parent = -1;
  std::uint32_t depth = 0;
  bool in_loop = false;  ///< some ancestor repeats its body (LOOP, WHENEVER)
  std::vector<std::int32_t> children;
};

class ExpandedPlan {
public:
  explicit ExpandedPlan(const PlanFile& plan);

  const std::vector<PlanInstance>& instances() const { return instances_; }
  const PlanInstance& at(std::int32_t index) const { return instances_[static_cast<std::size_t>(index)]; }

  /// The deepest instance that contains both.
  std::int32_t common_ancestor(std::int32_t a, std::int32_t b) const;
  /// The child of `ancestor` on the path to `descendant`.
  std::int32_t child_towards(std::int32_t ancestor, std::int32_t descendant) const;
  /// True when instance `a` must have ended before instance `b` starts.
  bool must_end_before(std::int32_t a, std::int32_t b) const;

private:
  std::int32_t add(const PlanNode& node, std::int32_t parent, bool in_loop);
  void build_happens_before();
  void edge(std::uint32_t from, std::uint32_t to) { successors_[from].push_back(to); }
  static std::uint32_t entry(std::int32_t i) { return 2u * static_cast<std::uint32_t>(i); }
  static std::uint32_t exit(std::int32_t i) { return 2u * static_cast<std::uint32_t>(i) + 1u; }

  const PlanFile& plan_;
  std::vector<PlanInstance> instances_;
  std::vector<std::vector<std::uint32_t>> successors_;
};

}  // namespace rtgen

#endif  // RTGEN_CHECK_EXPANDED_PLAN_H_
