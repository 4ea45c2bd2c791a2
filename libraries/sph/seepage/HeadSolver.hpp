#pragma once
// The sparse linear solve of the seepage head: conjugate gradient (the matrix
// is symmetric positive definite) with an incomplete-Cholesky or diagonal
// preconditioner, started from the previous step's head.
#include "sph/core/Types.hpp"
#include "sph/seepage/SeepageControls.hpp"

#include <string>
#include <vector>

namespace sph {

struct MatrixEntry {
    int row, col;
    Real value;
};

struct SolveReport {
    int iterations = 0;
    Real initialResidual = 0;  // |b - A x0| / |b| of the first guess
    Real finalResidual = 0;
    bool converged = true;
    // OpenFOAM's line: "DICPCG:  Solving for head, Initial residual = ..., Final residual = ..., No Iterations N".
    std::string line(const std::string& preconditioner) const;
};

// Solves A x = b for the n unknowns; x holds the first guess on entry.
// `entries` may list a position more than once (the values add).
SolveReport solveHead(int n, const std::vector<MatrixEntry>& entries, const std::vector<Real>& b, std::vector<Real>& x,
                      const SeepageControls& c);

}  // namespace sph
