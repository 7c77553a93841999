// Copyright (c) 2026 The Mesh_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later

#ifndef CGAL_MESH_DENOISING_EIGEN_CONJUGATE_GRADIENT_TRAITS_H
#define CGAL_MESH_DENOISING_EIGEN_CONJUGATE_GRADIENT_TRAITS_H

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <CGAL/Mesh_denoising/internal/global_cg.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <memory>

namespace CGAL {
namespace Mesh_denoising {

/// \ingroup PkgMeshDenoisingRef
/// A model of `SparseLinearAlgebraWithFactorTraits_d` for symmetric positive definite systems:
/// Eigen's Jacobi-preconditioned conjugate gradient on the lower triangle of the matrix.
/// Unlike `CGAL::Eigen_solver_traits`, `linear_solver(B, X)` starts from the value `X` holds,
/// so a good initial guess (the input normals, for the global scheme) saves most iterations.
/// It is the default solver of `filter_face_normals_global()`, which recognises it and then
/// runs the same method (Jacobi-preconditioned conjugate gradient from the input normals, the
/// same stopping rule) itself, without assembling the matrix: matrix-free products, the three
/// coordinates in one pass, in parallel under `CGAL::Parallel_tag`.
class Eigen_conjugate_gradient_traits
{
public:
  using NT = double; ///< the number type
  using Matrix = CGAL::Eigen_sparse_symmetric_matrix<double>; ///< the system's matrix
  using Vector = CGAL::Eigen_vector<double>;                  ///< a right-hand side or solution
  /// the Eigen solver behind it
  using Solver = Eigen::ConjugateGradient<Matrix::EigenType, Eigen::Lower,
                                          Eigen::DiagonalPreconditioner<double>>;

  /// Creates a solver that stops at relative residual `tolerance` or after `max_iterations`
  /// iterations (0: Eigen's default, twice the system size).
  explicit Eigen_conjugate_gradient_traits(double tolerance = 1e-6, int max_iterations = 0)
    : m_solver(std::make_shared<Solver>()), m_tolerance(tolerance),
      m_max_iterations(max_iterations)
  {
    m_solver->setTolerance(tolerance);
    if(max_iterations > 0)
      m_solver->setMaxIterations(max_iterations);
  }

  /// The Eigen solver, e.g. to read `iterations()` and `error()` after a solve through
  /// `linear_solver()`.
  Solver& solver() { return *m_solver; }

  /// The relative residual at which an iteration stops.
  double tolerance() const { return m_tolerance; }
  /// The largest number of iterations (0: twice the system size).
  int max_iterations() const { return m_max_iterations; }

  /// Prepares to solve with `A`, which must outlive the solves. Sets `D` to 1.
  bool factor(const Matrix& A, NT& D)
  {
    D = 1;
    m_solver->compute(A.eigen_object());
    return m_solver->info() == Eigen::Success;
  }

  /// Solves `A X = B` for the matrix given to `factor()`, starting from `X`.
  /// Returns false if the iteration did not reach the tolerance.
  bool linear_solver(const Vector& B, Vector& X)
  {
    const Vector::EigenType guess = X.eigen_object();
    const Vector::EigenType solution = m_solver->solveWithGuess(B.eigen_object(), guess);
    X = solution;
    return m_solver->info() == Eigen::Success;
  }

private:
  std::shared_ptr<Solver> m_solver;
  double m_tolerance;
  int m_max_iterations;
};

namespace internal {
template <>
struct Has_matrix_free_global_solve<Eigen_conjugate_gradient_traits> : std::true_type
{
  static Cg_settings settings(const Eigen_conjugate_gradient_traits& s)
  {
    return {s.tolerance(), s.max_iterations()};
  }
};
} // namespace internal

} // namespace Mesh_denoising
} // namespace CGAL

#endif // CGAL_MESH_DENOISING_EIGEN_CONJUGATE_GRADIENT_TRAITS_H
