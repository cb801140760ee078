//===- determinant_builder.cpp - Symbolic determinant of a square matrix --===//
#include "rtgen/control/determinant_builder.hpp"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <map>
#include <numeric>

namespace rtgen {
namespace {

class Laplace {
public:
  Laplace(ExprGraph& g, const std::vector<std::vector<Sym>>& matrix, std::vector<std::size_t> rows)
      : g_(g), matrix_(matrix), rows_(std::move(rows)) {}

  // det of the rows rows_[k..] and the columns of `columns` (a bit set).
  Sym minor(std::size_t k, std::uint32_t columns) {
    if (k == rows_.size()) return g_.constant(1.0);
    const auto found = memo_.find(columns);
    if (found != memo_.end()) return found->second;
    Sym sum = g_.constant(0.0);
    std::size_t position = 0;  // of the column among `columns`: the cofactor's sign
    for (std::size_t c = 0; c < matrix_.size(); ++c) {
      if ((columns & (1u << c)) == 0) continue;
      const Sym entry = matrix_[rows_[k]][c];
      if (!entry.is_zero()) {
        const Sym term = entry * minor(k + 1, columns & ~(1u << c));
        sum = position % 2 == 0 ? sum + term : sum - term;
      }
      ++position;
    }
    memo_.emplace(columns, sum);
    return sum;
  }

private:
  ExprGraph& g_;
  const std::vector<std::vector<Sym>>& matrix_;
  std::vector<std::size_t> rows_;
  std::map<std::uint32_t, Sym> memo_;  // one row count per column count: the mask says it all
};

std::size_t zeros_in(const std::vector<Sym>& row) {
  return static_cast<std::size_t>(std::count_if(row.begin(), row.end(), [](Sym s) { return s.is_zero(); }));
}

// The parity of the permutation `order` (true: odd).
bool odd(std::vector<std::size_t> order) {
  bool parity = false;
  for (std::size_t i = 0; i < order.size(); ++i) {
    while (order[i] != i) {
      std::swap(order[i], order[order[i]]);
      parity = !parity;
    }
  }
  return parity;
}

}  // namespace

Sym build_determinant(ExprGraph& g, const std::vector<std::vector<Sym>>& matrix) {
  const std::size_t n = matrix.size();
  assert(n <= 16);
  std::vector<std::size_t> rows(n);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::stable_sort(rows.begin(), rows.end(),
                   [&](std::size_t a, std::size_t b) { return zeros_in(matrix[a]) > zeros_in(matrix[b]); });
  const bool flip = odd(rows);
  const Sym det = Laplace(g, matrix, rows).minor(0, n == 0 ? 0u : (1u << n) - 1u);
  return flip ? -det : det;
}

}  // namespace rtgen
