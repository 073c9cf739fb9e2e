#ifndef ljcz_solver_tangent_solver_h
#define ljcz_solver_tangent_solver_h

#include <ljcz/solver/solver_parameters.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <Amesos_BaseSolver.h>
#include <Epetra_LinearProblem.h>

#include <memory>
#include <string>
#include <vector>

namespace ljcz
{
/**
 * The linear solve of the sparse strategy: the whole tangent, handed over once per Newton
 * iteration (initialize) and applied to every right-hand side of that iteration. The
 * factorisation or preconditioner is set up at the first solve, so a tangent that is
 * never solved with costs nothing here.
 */
class TangentSolver
{
public:
  using VectorType = dealii::TrilinosWrappers::MPI::Vector;

  /// What the set-ups cost so far: factorisations (direct) or multigrid set-ups
  /// (iterative), and their wall seconds on this rank.
  struct Statistics
  {
    unsigned int factorisations        = 0;
    double       factorisation_seconds = 0.;
    /// Direct: solves made by GMRES with an earlier factorisation as the preconditioner
    /// (Factorisation reuse), their GMRES iterations, and the GMRES attempts that did not
    /// converge (each of them followed by a factorisation).
    unsigned int reused_solves    = 0;
    unsigned int reuse_iterations = 0;
    unsigned int reuse_fallbacks  = 0;
  };

  virtual ~TangentSolver() = default;

  virtual void
  initialize(const dealii::TrilinosWrappers::SparseMatrix &tangent) = 0;

  /// False when the solve did not reach its tolerance; failure() then says why.
  virtual bool
  solve(const VectorType &rhs, VectorType &solution) = 0;

  /// What went wrong in the last failed solve, naming the entries to change.
  const std::string &
  failure() const
  {
    return failure_message;
  }

  const Statistics &
  statistics() const
  {
    return spent;
  }

protected:
  std::string failure_message;
  Statistics  spent;
};

/**
 * A sparse direct factorisation (Trilinos Amesos: MUMPS, KLU or LAPACK). The symbolic
 * analysis (ordering) is done once per sparsity pattern, and the numeric factorisation
 * at the first solve with a tangent. With Factorisation reuse, a tangent is first solved
 * by GMRES preconditioned with the factors of an earlier one, and factorised only when
 * that does not converge within the entry's iterations: from one Newton iteration to the
 * next most points move a little along their laws, and the tangent changes little.
 */
class DirectTangentSolver : public TangentSolver
{
public:
  DirectTangentSolver(const std::string &amesos_solver,
                      unsigned int       reuse_iterations,
                      double             reuse_tolerance);

  void
  initialize(const dealii::TrilinosWrappers::SparseMatrix &tangent) override;

  bool
  solve(const VectorType &rhs, VectorType &solution) override;

private:
  /// False, with failure() set, when the numeric factorisation fails.
  bool
  factorise();

  /// solution = the factorised tangent's inverse times rhs.
  void
  apply_factors(const VectorType &rhs, VectorType &solution);

  /// GMRES on the current tangent, preconditioned by the factors: did it converge?
  bool
  solve_with_earlier_factors(const VectorType &rhs, VectorType &solution);

  std::string                                   solver_name;
  unsigned int                                  reuse_iterations;
  double                                        reuse_tolerance;
  const dealii::TrilinosWrappers::SparseMatrix *matrix = nullptr;
  Epetra_LinearProblem                          problem;
  std::unique_ptr<Amesos_BaseSolver>            amesos;
  /// The matrix whose pattern was analysed, whether it holds factors (of some earlier
  /// values), and whether they are of its values now.
  const Epetra_CrsMatrix *analysed        = nullptr;
  bool                    factors_held    = false;
  bool                    factors_current = false;
};

/**
 * GMRES preconditioned by algebraic multigrid (Trilinos ML) with the rigid translations
 * of the DG space as its near-null space. GMRES rather than CG because the tangent
 * loses its symmetry where friction slips. For meshes whose every face is cohesive,
 * where the condensed strategy does not apply and a direct factorisation of a 3D
 * tangent grows with the fill-in.
 */
template <int dim> class IterativeTangentSolver : public TangentSolver
{
public:
  IterativeTangentSolver(const dealii::DoFHandler<dim> &dof_handler,
                         const LinearSolverParameters  &parameters);

  void
  initialize(const dealii::TrilinosWrappers::SparseMatrix &tangent) override;

  bool
  solve(const VectorType &rhs, VectorType &solution) override;

private:
  void
  set_up_multigrid();

  const dealii::TrilinosWrappers::SparseMatrix *matrix = nullptr;
  /// Is the multigrid hierarchy that of the matrix's current values?
  bool                                      multigrid_current = false;
  double                                    tolerance;
  unsigned int                              max_iterations;
  std::vector<std::vector<bool>>            constant_modes;
  dealii::TrilinosWrappers::PreconditionAMG amg;
};

/// The solver the prm's Linear solver entries choose for the sparse strategy.
template <int dim>
std::unique_ptr<TangentSolver>
make_tangent_solver(const dealii::DoFHandler<dim> &dof_handler,
                    const LinearSolverParameters  &parameters);
} // namespace ljcz

#endif
