#include "sph/seepage/HeadSolver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <sstream>

namespace sph {

namespace {

template <class Preconditioner>
SolveReport run(const Eigen::SparseMatrix<Real>& A, const Eigen::Map<const Eigen::VectorXd>& b, Eigen::Map<Eigen::VectorXd>& x,
                const SeepageControls& c) {
    SolveReport r;
    const Real bNorm = b.norm();
    if (bNorm == 0) {  // no head difference anywhere: the head is zero
        x.setZero();
        return r;
    }
    r.initialResidual = (b - A * x).norm() / bNorm;
    if (r.initialResidual <= c.tolerance) { r.finalResidual = r.initialResidual; return r; }
    Eigen::ConjugateGradient<Eigen::SparseMatrix<Real>, Eigen::Lower | Eigen::Upper, Preconditioner> cg;
    cg.setTolerance(c.tolerance);
    cg.setMaxIterations(c.maxIter);
    cg.compute(A);
    const Eigen::VectorXd guess = x;
    x = cg.solveWithGuess(b, guess);
    r.iterations = int(cg.iterations());
    r.finalResidual = (b - A * x).norm() / bNorm;
    r.converged = cg.info() == Eigen::Success || r.finalResidual <= c.tolerance;  // Eigen checks its recursive residual
    return r;
}

}  // namespace

std::string SolveReport::line(const std::string& preconditioner) const {
    std::ostringstream o;
    o << (preconditioner == "diagonal" ? "DPCG" : "ICPCG") << ":  Solving for head, Initial residual = " << initialResidual
      << ", Final residual = " << finalResidual << ", No Iterations " << iterations;
    return o.str();
}

SolveReport solveHead(int n, const std::vector<MatrixEntry>& entries, const std::vector<Real>& b, std::vector<Real>& x,
                      const SeepageControls& c) {
    std::vector<Eigen::Triplet<Real>> t;
    t.reserve(entries.size());
    for (const auto& e : entries) t.emplace_back(e.row, e.col, e.value);
    Eigen::SparseMatrix<Real> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    const Eigen::Map<const Eigen::VectorXd> bv(b.data(), n);
    Eigen::Map<Eigen::VectorXd> xv(x.data(), n);
    if (c.preconditioner == "diagonal") return run<Eigen::DiagonalPreconditioner<Real>>(A, bv, xv, c);
    return run<Eigen::IncompleteCholesky<Real>>(A, bv, xv, c);
}

}  // namespace sph
