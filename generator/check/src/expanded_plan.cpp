//===- expanded_plan.cpp - The body with compound tasks expanded ----------===//
#include "rtgen/check/expanded_plan.hpp"

#include <deque>
#include <map>
#include <string>

namespace rtgen {

ExpandedPlan::ExpandedPlan(const PlanFile& plan) : plan_(plan) {
  if (plan.body) add(*plan.body, -1, false);
  build_happens_before();
}

std::int32_t ExpandedPlan::add(const PlanNode& node, std::int32_t parent, bool in_loop) {
  const auto index = static_cast<std::int32_t>(instances_.size());
  PlanInstance instance;
  instance.node = &node;
  instance.parent = parent;
  instance.depth = parent < 0 ? 0 : at(parent).depth + 1;
  instance.in_loop = in_loop;
  instances_.push_back(std::move(instance));
  const bool repeats = node.kind == PlanKind::Loop || node.kind == PlanKind::Whenever;
  if (node.kind == PlanKind::TaskRef && node.ref == RefKind::Compound) {
    const Declaration* decl = plan_.find_plan(node.name);
    if (decl != nullptr && decl->body) {
      const std::int32_t child = add(*decl->body, index, in_loop);
      instances_[static_cast<std::size_t>(index)].children.push_back(child);
    }
    return index;
  }
  for (const PlanNodePtr& child_node : node.children) {
    const std::int32_t child = add(*child_node, index, in_loop || repeats);
    instances_[static_cast<std::size_t>(index)].children.push_back(child);
  }
  return index;
}

void ExpandedPlan::build_happens_before() {
  successors_.assign(2 * instances_.size(), {});
  std::map<std::string, std::vector<std::int32_t>> blocks;
  std::map<std::string, std::vector<std::int32_t>> unblocks;
  for (std::size_t i = 0; i < instances_.size(); ++i) {
    const auto index = static_cast<std::int32_t>(i);
    const PlanInstance& instance = instances_[i];
    const std::vector<std::int32_t>& children = instance.children;
    if (instance.node->kind == PlanKind::Block) blocks[instance.node->name].push_back(index);
    if (instance.node->kind == PlanKind::Unblock) unblocks[instance.node->name].push_back(index);
    if (children.empty()) {
      edge(entry(index), exit(index));
      continue;
    }
    const bool sequential = instance.node->kind == PlanKind::Seq || instance.node->kind == PlanKind::StrongError;
    if (sequential) {
      edge(entry(index), entry(children.front()));
      for (std::size_t c = 0; c + 1 < children.size(); ++c) edge(exit(children[c]), entry(children[c + 1]));
      edge(exit(children.back()), exit(index));
    } else {
      for (std::int32_t child : children) {
        edge(entry(index), entry(child));
        edge(exit(child), exit(index));
      }
    }
  }
  // BLOCK(p) ends after UNBLOCK(p) has run, when there is exactly one UNBLOCK(p)
  // and neither repeats (with several, or in a loop, no single one is known).
  for (const auto& [point, unblock_sites] : unblocks) {
    if (unblock_sites.size() != 1 || at(unblock_sites.front()).in_loop) continue;
    for (std::int32_t block : blocks[point]) {
      if (!at(block).in_loop) edge(entry(unblock_sites.front()), exit(block));
    }
  }
}

std::int32_t ExpandedPlan::common_ancestor(std::int32_t a, std::int32_t b) const {
  while (at(a).depth > at(b).depth) a = at(a).parent;
  while (at(b).depth > at(a).depth) b = at(b).parent;
  while (a != b) {
    a = at(a).parent;
    b = at(b).parent;
  }
  return a;
}

std::int32_t ExpandedPlan::child_towards(std::int32_t ancestor, std::int32_t descendant) const {
  while (at(descendant).parent != ancestor) descendant = at(descendant).parent;
  return descendant;
}

bool ExpandedPlan::must_end_before(std::int32_t a, std::int32_t b) const {
  const std::uint32_t target = entry(b);
  std::vector<bool> seen(successors_.size(), false);
  std::deque<std::uint32_t> queue{exit(a)};
  seen[exit(a)] = true;
  while (!queue.empty()) {
    const std::uint32_t event = queue.front();
    queue.pop_front();
    if (event == target) return true;
    for (std::uint32_t next : successors_[event]) {
      if (!seen[next]) {
        seen[next] = true;
        queue.push_back(next);
      }
    }
  }
  return false;
}

}  // namespace rtgen
