//===- determinant_builder.hpp - Symbolic determinant of a square matrix -*- C++ -*-===//
//
// det A by Laplace expansion along rows, with every minor computed once (keyed by
// its set of columns): at most n 2^(n-1) products for a dense n x n matrix (192
// for 6 x 6), far fewer when structural zeros prune the expansion. Rows are
// expanded sparsest first. Straight-line, no division, no pivoting: an exact
// polynomial in the entries, accurate to a few ulps of the sum of the magnitudes
// of its terms (enough for a singularity observer's threshold).
//
//===----------------------------------------------------------------------===//
#ifndef RTGEN_CONTROL_DETERMINANT_BUILDER_H_
#define RTGEN_CONTROL_DETERMINANT_BUILDER_H_

#include <vector>

#include "rtgen/control/expr_graph.hpp"

namespace rtgen {

/// det of `matrix` (matrix[row][column], square, at most 16 x 16).
Sym build_determinant(ExprGraph& g, const std::vector<std::vector<Sym>>& matrix);

}  // namespace rtgen

#endif  // RTGEN_CONTROL_DETERMINANT_BUILDER_H_
