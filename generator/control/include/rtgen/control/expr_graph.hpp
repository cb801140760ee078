//===- expr_graph.hpp - Symbolic scalar expressions --------------*- C++ -*-===//
//
// A hash-consed DAG of scalar expressions over double constants and named inputs.
// The kinematics and dynamics builders run their algorithms on `Sym` values, with
// the robot's constants as constant nodes; expr_emitter prints the result as
// straight-line C++. Every constructor folds what it can, so structural zeros
// never reach the emitted code:
//
//   constants         c1 op c2 -> c
//   identities        x + 0, x - 0, 1 * x -> x;   0 * x, x - x -> 0
//   signs             -(-x) -> x,  -(x - y) -> y - x,  x + (-y) -> x - y,
//                     (-x) * y -> -(x * y),  c * x with c < 0 -> -((-c) * x)
//   scaling           c1 * (c2 * x) -> (c1 * c2) * x,  (c * x) * y -> c * (x * y)
//   cancellation      (x + y) - x -> y,  (x - y) - x -> -y,  x - (x - y) -> y,
//                     (x - y) + y -> x,  and their mirror images
//   like terms        c1 * x + c2 * x -> (c1 + c2) * x,  x - (-c) -> x + c
//
// The scaling, cancellation and like-term rules hold in real arithmetic, not bit for bit in
// floating point: they change how the emitted code rounds (by a few ulps), not
// what it computes. They are what lets z x (d z) and o_{i+1} - o_i fold to zero
// when o_{i+1} = o_i + d z (a spherical wrist).
//
// Identical expressions are one node (common subexpressions are shared). Nodes are
// numbered in creation order, which is a topological order, and each records the
// label current when it was created (the robot-model source location it comes
// from), for the traceability comments of the emitted code.
//
//   ExprGraph g;
//   Sym c = g.input("c1", "cfg.cos_theta[0]");
//   Sym x = g.constant(0.4318) * c + g.constant(0.0) * c;   // one node: 0.4318 * c1
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_EXPR_GRAPH_H_
#define RTGEN_CONTROL_EXPR_GRAPH_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace rtgen {

using ExprId = std::uint32_t;

enum class ExprOp : std::uint8_t { Constant, Input, Add, Sub, Mul, Neg };

struct ExprNode {
  ExprOp op = ExprOp::Constant;
  ExprId lhs = 0;            ///< first operand (Add, Sub, Mul, Neg)
  ExprId rhs = 0;            ///< second operand (Add, Sub, Mul)
  double value = 0.0;        ///< Constant
  std::uint32_t input = 0;   ///< Input: index into ExprGraph::inputs()
  std::uint32_t label = 0;   ///< index into ExprGraph::labels(); 0 is "no label"
};

/// An input of the generated function: the local it is read into and where from.
struct ExprInput {
  std::string name;    ///< C++ local, e.g. "c1"
  std::string source;  ///< C++ expression it is loaded from, e.g. "cfg.cos_theta[0]"
};

class ExprGraph;

/// A scalar expression: a node of one graph. Arithmetic folds as described above.
class Sym {
public:
  Sym() = default;
  Sym(ExprGraph* graph, ExprId id) : graph_(graph), id_(id) {}

  ExprGraph* graph() const { return graph_; }
  ExprId id() const { return id_; }
  bool is_constant() const;
  /// The constant's value; only for is_constant().
  double value() const;
  bool is_zero() const { return is_constant() && value() == 0.0; }

  friend Sym operator+(Sym a, Sym b);
  friend Sym operator-(Sym a, Sym b);
  friend Sym operator*(Sym a, Sym b);
  friend Sym operator-(Sym a);
  friend Sym operator*(double a, Sym b);

private:
  ExprGraph* graph_ = nullptr;
  ExprId id_ = 0;
};

class ExprGraph {
public:
  ExprGraph();

  Sym constant(double value);
  /// A named input; asking twice for the same name gives the same node.
  Sym input(const std::string& name, const std::string& source);
  Sym add(Sym a, Sym b);
  Sym sub(Sym a, Sym b);
  Sym mul(Sym a, Sym b);
  Sym neg(Sym a);

  /// Nodes created from now on carry `text` (until the next call).
  void set_label(const std::string& text);

  const ExprNode& node(ExprId id) const { return nodes_[id]; }
  std::size_t size() const { return nodes_.size(); }
  const std::vector<ExprInput>& inputs() const { return inputs_; }
  const std::vector<std::string>& labels() const { return labels_; }

private:
  using Key = std::tuple<ExprOp, ExprId, ExprId, std::uint64_t>;

  const ExprNode& at(Sym s) const { return nodes_[s.id()]; }
  bool is(Sym s, ExprOp op) const { return at(s).op == op; }
  bool is_value(Sym s, double v) const { return is(s, ExprOp::Constant) && at(s).value == v; }
  Sym make(ExprOp op, ExprId lhs, ExprId rhs, double value, std::uint32_t input);
  Sym make_product(Sym constant, Sym x);
  std::optional<Sym> cancel_difference(Sym a, Sym b);
  std::optional<Sym> like_terms(Sym a, Sym b, double sign);

  std::vector<ExprNode> nodes_;
  std::vector<ExprInput> inputs_;
  std::vector<std::string> labels_;
  std::map<std::string, std::uint32_t> label_index_;
  std::map<Key, ExprId> interned_;
  std::uint32_t current_label_ = 0;
};

}  // namespace rtgen

#endif  // RTGEN_CONTROL_EXPR_GRAPH_H_
