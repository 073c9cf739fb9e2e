#include <ljcz/solver/tangent_solver.h>

#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/component_mask.h>
#include <deal.II/lac/solver_gmres.h>

#include <Amesos.h>

#include <iomanip>
#include <sstream>

namespace ljcz
{
DirectTangentSolver::DirectTangentSolver(const std::string &amesos_solver,
                                         const unsigned int reuse_iterations,
                                         const double       reuse_tolerance)
    : solver_name(amesos_solver), reuse_iterations(reuse_iterations),
      reuse_tolerance(reuse_tolerance)
{
}

void
DirectTangentSolver::initialize(const dealii::TrilinosWrappers::SparseMatrix &tangent)
{
  matrix          = &tangent;
  factors_current = false;
}

bool
DirectTangentSolver::factorise()
{
  dealii::Timer           clock;
  const Epetra_CrsMatrix &epetra = matrix->trilinos_matrix();
  // The tangent keeps its Epetra matrix and pattern from one Newton iteration to the
  // next (its values are copied in place), so one ordering serves the whole run.
  if (&epetra != analysed)
    {
      problem.SetOperator(const_cast<Epetra_CrsMatrix *>(&epetra));
      Amesos factory;
      amesos.reset(factory.Create(solver_name.c_str(), problem));
      AssertThrow(amesos != nullptr,
                  dealii::ExcMessage("Linear solver/Direct solver = " + solver_name +
                                     " is not available in this Trilinos"));
      AssertThrow(amesos->SymbolicFactorization() == 0,
                  dealii::ExcMessage("the symbolic factorisation of the tangent failed (" +
                                     solver_name + ")"));
      analysed     = &epetra;
      factors_held = false;
    }
  ++spent.factorisations;
  // A tangent can be singular along the path (MUMPS: INFOG(1) = -10 on the 20 mm UCS
  // cylinder far past its peak, doc/ucs.md, and on a block on rollers only,
  // tests/free_specimen.py): a failed Newton iteration, which the step control cuts back,
  // not the end of the run. Every rank takes the same branch, since the next Newton
  // iteration is collective.
  int local = amesos->NumericFactorization() == 0 ? 1 : 0;
  int every = 0;
  epetra.Comm().MinAll(&local, &every, 1);
  const bool factorised = every == 1;
  spent.factorisation_seconds += clock.wall_time();
  if (!factorised)
    failure_message = "the numeric factorisation of the tangent failed (" + solver_name +
                      ": singular or too ill-conditioned; if from the first step on, the "
                      "specimen is free to move: check its Boundary condition entries)";
  factors_current = factorised;
  factors_held    = factorised;
  return factorised;
}

void
DirectTangentSolver::apply_factors(const VectorType &rhs, VectorType &solution)
{
  problem.SetLHS(&solution.trilinos_vector());
  problem.SetRHS(const_cast<Epetra_MultiVector *>(
      static_cast<const Epetra_MultiVector *>(&rhs.trilinos_vector())));
  AssertThrow(amesos->Solve() == 0,
              dealii::ExcMessage("the direct solve with the factorised tangent failed (" +
                                 solver_name + ")"));
}

bool
DirectTangentSolver::solve_with_earlier_factors(const VectorType &rhs, VectorType &solution)
{
  struct EarlierFactors
  {
    DirectTangentSolver *solver;
    void
    vmult(VectorType &dst, const VectorType &src) const
    {
      solver->apply_factors(src, dst);
    }
  } preconditioner{this};
  // Right preconditioning: the tolerance bounds the current tangent's own residual.
  dealii::SolverControl control(reuse_iterations, reuse_tolerance * rhs.l2_norm(), false, false);
  dealii::SolverGMRES<VectorType> gmres(
      control, dealii::SolverGMRES<VectorType>::AdditionalData(reuse_iterations + 2, true));
  solution = 0.;
  try
    {
      gmres.solve(*matrix, solution, rhs, preconditioner);
    }
  catch (const dealii::SolverControl::NoConvergence &)
    {
      ++spent.reuse_fallbacks;
      return false;
    }
  ++spent.reused_solves;
  spent.reuse_iterations += control.last_step();
  return true;
}

bool
DirectTangentSolver::solve(const VectorType &rhs, VectorType &solution)
{
  if (!factors_current && factors_held && reuse_iterations > 0 &&
      &matrix->trilinos_matrix() == analysed && solve_with_earlier_factors(rhs, solution))
    return true;
  if (!factors_current && !factorise())
    return false;
  apply_factors(rhs, solution);
  return true;
}

template <int dim>
IterativeTangentSolver<dim>::IterativeTangentSolver(const dealii::DoFHandler<dim> &dof_handler,
                                                    const LinearSolverParameters  &parameters)
    : tolerance(parameters.iterative_tolerance), max_iterations(parameters.max_linear_iterations)
{
  dealii::DoFTools::extract_constant_modes(
      dof_handler, dealii::ComponentMask(dim, true), constant_modes);
}

template <int dim>
void
IterativeTangentSolver<dim>::initialize(const dealii::TrilinosWrappers::SparseMatrix &tangent)
{
  matrix            = &tangent;
  multigrid_current = false;
}

template <int dim>
void
IterativeTangentSolver<dim>::set_up_multigrid()
{
  dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
  data.elliptic       = true;
  data.constant_modes = constant_modes;
  // Four Chebyshev sweeps: the fastest of the settings tried on a 3D tetrahedral block
  // (17 652 dofs: 139-208 GMRES iterations to 1e-10, against 228-324 with two sweeps;
  // ILU smoothing and aggregation thresholds 1e-4 to 0.1 were no faster).
  data.smoother_sweeps       = 4;
  data.aggregation_threshold = 1e-4;
  dealii::Timer clock;
  amg.initialize(*matrix, data);
  multigrid_current = true;
  ++spent.factorisations;
  spent.factorisation_seconds += clock.wall_time();
}

template <int dim>
bool
IterativeTangentSolver<dim>::solve(const VectorType &rhs, VectorType &solution)
{
  // Relative to the right-hand side: Newton's own residual test decides convergence,
  // the linear solve only has to be accurate enough not to slow it down. Right
  // preconditioning, so that the tolerance applies to the true residual, not to the
  // preconditioned one (whose scale the AMG sets).
  if (!multigrid_current)
    set_up_multigrid();
  dealii::SolverControl           control(max_iterations, tolerance * rhs.l2_norm());
  dealii::SolverGMRES<VectorType> gmres(control,
                                        dealii::SolverGMRES<VectorType>::AdditionalData(100, true));
  solution = 0.;
  try
    {
      gmres.solve(*matrix, solution, rhs, amg);
    }
  catch (const dealii::SolverControl::NoConvergence &failed)
    {
      std::ostringstream message;
      message << "the iterative linear solve (GMRES with AMG) did not converge in "
              << failed.last_step << " iterations (residual " << std::scientific
              << std::setprecision(2) << failed.last_residual / std::max(rhs.l2_norm(), 1e-300)
              << " of the right-hand side; Linear solver/Iterative tolerance = " << tolerance
              << "): set Linear solver/Strategy = sparse direct, or raise Linear "
                 "solver/Maximum linear iterations";
      failure_message = message.str();
      return false;
    }
  return true;
}

template <int dim>
std::unique_ptr<TangentSolver>
make_tangent_solver(const dealii::DoFHandler<dim> &dof_handler,
                    const LinearSolverParameters  &parameters)
{
  if (parameters.strategy == LinearSolverParameters::Strategy::sparse_iterative)
    return std::make_unique<IterativeTangentSolver<dim>>(dof_handler, parameters);
  return std::make_unique<DirectTangentSolver>(
      parameters.direct_solver, parameters.factorisation_reuse, parameters.iterative_tolerance);
}

template class IterativeTangentSolver<2>;
template class IterativeTangentSolver<3>;
template std::unique_ptr<TangentSolver>
make_tangent_solver<2>(const dealii::DoFHandler<2> &, const LinearSolverParameters &);
template std::unique_ptr<TangentSolver>
make_tangent_solver<3>(const dealii::DoFHandler<3> &, const LinearSolverParameters &);
} // namespace ljcz
