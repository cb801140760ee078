//===- expr_graph.cpp - Symbolic scalar expressions -----------------------===//
#include "rtgen/control/expr_graph.hpp"

#include <cassert>
#include <cstring>
#include <utility>

namespace rtgen {
namespace {

std::uint64_t bits_of(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

}  // namespace

bool Sym::is_constant() const { return graph_->node(id_).op == ExprOp::Constant; }

double Sym::value() const {
  assert(is_constant());
  return graph_->node(id_).value;
}

Sym operator+(Sym a, Sym b) { return a.graph()->add(a, b); }
Sym operator-(Sym a, Sym b) { return a.graph()->sub(a, b); }
Sym operator*(Sym a, Sym b) { return a.graph()->mul(a, b); }
Sym operator-(Sym a) { return a.graph()->neg(a); }
Sym operator*(double a, Sym b) { return b.graph()->mul(b.graph()->constant(a), b); }

ExprGraph::ExprGraph() {
  labels_.emplace_back();
  label_index_[""] = 0;
}

void ExprGraph::set_label(const std::string& text) {
  const auto [it, inserted] = label_index_.emplace(text, static_cast<std::uint32_t>(labels_.size()));
  if (inserted) labels_.push_back(text);
  current_label_ = it->second;
}

Sym ExprGraph::make(ExprOp op, ExprId lhs, ExprId rhs, double value, std::uint32_t input) {
  const Key key{op, lhs, rhs, op == ExprOp::Constant ? bits_of(value) : input};
  const auto found = interned_.find(key);
  if (found != interned_.end()) return Sym(this, found->second);
  ExprNode node;
  node.op = op;
  node.lhs = lhs;
  node.rhs = rhs;
  node.value = value;
  node.input = input;
  node.label = current_label_;
  const auto id = static_cast<ExprId>(nodes_.size());
  nodes_.push_back(node);
  interned_.emplace(key, id);
  return Sym(this, id);
}

Sym ExprGraph::constant(double value) {
  if (value == 0.0) value = 0.0;  // one zero: -0.0 folds to +0.0
  return make(ExprOp::Constant, 0, 0, value, 0);
}

Sym ExprGraph::input(const std::string& name, const std::string& source) {
  std::uint32_t index = 0;
  while (index < inputs_.size() && inputs_[index].name != name) ++index;
  if (index == inputs_.size()) inputs_.push_back({name, source});
  return make(ExprOp::Input, 0, 0, 0.0, index);
}

Sym ExprGraph::add(Sym a, Sym b) {
  if (is(a, ExprOp::Constant) && is(b, ExprOp::Constant)) return constant(at(a).value + at(b).value);
  if (is_value(a, 0.0)) return b;
  if (is_value(b, 0.0)) return a;
  if (is(a, ExprOp::Neg)) return sub(b, Sym(this, at(a).lhs));
  if (is(b, ExprOp::Neg)) return sub(a, Sym(this, at(b).lhs));
  if (is(a, ExprOp::Sub) && at(a).rhs == b.id()) return Sym(this, at(a).lhs);  // (x - b) + b
  if (is(b, ExprOp::Sub) && at(b).rhs == a.id()) return Sym(this, at(b).lhs);  // a + (x - a)
  if (const std::optional<Sym> merged = like_terms(a, b, 1.0)) return *merged;
  // Commutative: constants first, then by creation order.
  if (is(b, ExprOp::Constant) || (!is(a, ExprOp::Constant) && b.id() < a.id())) std::swap(a, b);
  return make(ExprOp::Add, a.id(), b.id(), 0.0, 0);
}

Sym ExprGraph::sub(Sym a, Sym b) {
  if (is(a, ExprOp::Constant) && is(b, ExprOp::Constant)) return constant(at(a).value - at(b).value);
  if (is_value(b, 0.0)) return a;
  if (is_value(a, 0.0)) return neg(b);
  if (a.id() == b.id()) return constant(0.0);
  if (is(b, ExprOp::Neg)) return add(a, Sym(this, at(b).lhs));
  if (is(a, ExprOp::Neg)) return neg(add(Sym(this, at(a).lhs), b));
  if (is(b, ExprOp::Constant) && at(b).value < 0.0) return add(a, constant(-at(b).value));
  if (const std::optional<Sym> cancelled = cancel_difference(a, b)) return *cancelled;
  if (const std::optional<Sym> merged = like_terms(a, b, -1.0)) return *merged;
  return make(ExprOp::Sub, a.id(), b.id(), 0.0, 0);
}

// a - b when one side contains the other as a term; nothing otherwise.
std::optional<Sym> ExprGraph::cancel_difference(Sym a, Sym b) {
  const ExprNode& l = at(a);
  const ExprNode& r = at(b);
  if (l.op == ExprOp::Add && l.lhs == b.id()) return Sym(this, l.rhs);        // (b + y) - b
  if (l.op == ExprOp::Add && l.rhs == b.id()) return Sym(this, l.lhs);        // (x + b) - b
  if (l.op == ExprOp::Sub && l.lhs == b.id()) return neg(Sym(this, l.rhs));   // (b - y) - b
  if (r.op == ExprOp::Add && r.lhs == a.id()) return neg(Sym(this, r.rhs));   // a - (a + y)
  if (r.op == ExprOp::Add && r.rhs == a.id()) return neg(Sym(this, r.lhs));   // a - (x + a)
  if (r.op == ExprOp::Sub && r.lhs == a.id()) return Sym(this, r.rhs);        // a - (a - y)
  return std::nullopt;
}

// c1 * x + sign * c2 * x -> (c1 + sign * c2) * x; nothing when a and b are not such terms.
std::optional<Sym> ExprGraph::like_terms(Sym a, Sym b, double sign) {
  const ExprNode& l = at(a);
  const ExprNode& r = at(b);
  if (l.op != ExprOp::Mul || r.op != ExprOp::Mul || l.rhs != r.rhs) return std::nullopt;
  if (nodes_[l.lhs].op != ExprOp::Constant || nodes_[r.lhs].op != ExprOp::Constant) return std::nullopt;
  return mul(constant(nodes_[l.lhs].value + sign * nodes_[r.lhs].value), Sym(this, l.rhs));
}

Sym ExprGraph::mul(Sym a, Sym b) {
  if (is(a, ExprOp::Constant) && is(b, ExprOp::Constant)) return constant(at(a).value * at(b).value);
  if (is(b, ExprOp::Constant)) std::swap(a, b);
  if (is(a, ExprOp::Constant)) {
    const double c = at(a).value;
    if (c == 0.0) return a;
    if (c == 1.0) return b;
    if (c == -1.0) return neg(b);
    if (c < 0.0) return neg(make_product(constant(-c), b));
    return make_product(a, b);
  }
  if (is(a, ExprOp::Neg)) return neg(mul(Sym(this, at(a).lhs), b));
  if (is(b, ExprOp::Neg)) return neg(mul(a, Sym(this, at(b).lhs)));
  // Constant factors move outwards: (c * x) * y -> c * (x * y).
  if (is(b, ExprOp::Mul) && nodes_[at(b).lhs].op == ExprOp::Constant) std::swap(a, b);
  if (is(a, ExprOp::Mul) && nodes_[at(a).lhs].op == ExprOp::Constant) {
    return mul(Sym(this, at(a).lhs), mul(Sym(this, at(a).rhs), b));
  }
  if (b.id() < a.id()) std::swap(a, b);
  return make(ExprOp::Mul, a.id(), b.id(), 0.0, 0);
}

// constant * x with a positive constant that is not 1.
Sym ExprGraph::make_product(Sym constant_factor, Sym x) {
  if (is(x, ExprOp::Neg)) return neg(make_product(constant_factor, Sym(this, at(x).lhs)));
  if (is(x, ExprOp::Mul) && nodes_[at(x).lhs].op == ExprOp::Constant) {
    return mul(constant(at(constant_factor).value * nodes_[at(x).lhs].value), Sym(this, at(x).rhs));
  }
  return make(ExprOp::Mul, constant_factor.id(), x.id(), 0.0, 0);
}

Sym ExprGraph::neg(Sym a) {
  if (is(a, ExprOp::Constant)) return constant(-at(a).value);
  if (is(a, ExprOp::Neg)) return Sym(this, at(a).lhs);
  if (is(a, ExprOp::Sub)) return sub(Sym(this, at(a).rhs), Sym(this, at(a).lhs));
  return make(ExprOp::Neg, a.id(), 0, 0.0, 0);
}

}  // namespace rtgen
