#include <ljcz/solver/stable_time_step.h>

#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ljcz
{
namespace
{
using VectorType = dealii::TrilinosWrappers::MPI::Vector;

/// K on the free dofs: the prescribed ones are held (zero in and out).
struct FreeDofOperator
{
  const dealii::TrilinosWrappers::SparseMatrix &matrix;
  const VectorType                             &free;
  mutable VectorType                            held;

  void
  vmult(VectorType &dst, const VectorType &src) const
  {
    held = src;
    held.scale(free);
    matrix.vmult(dst, held);
    dst.scale(free);
  }
};

/// M^-1, zero on the prescribed dofs.
struct InverseMass
{
  const VectorType &inverse_mass;

  void
  vmult(VectorType &dst, const VectorType &src) const
  {
    dst = src;
    dst.scale(inverse_mass);
  }
};

/// A value in [-1, 1) fixed by the global index (splitmix64), the same on every partition.
double
pseudo_random(const dealii::types::global_dof_index index)
{
  std::uint64_t z = static_cast<std::uint64_t>(index) + 0x9e3779b97f4a7c15ULL;
  z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return 2. * static_cast<double>(z >> 11) / 9007199254740992. - 1.;
}

/// The largest Gershgorin bound of the law's tangent over openings and slips up to twice
/// the cut-off opening, from an intact point (compression reaches its stiffest there).
template <int dim>
double
stiffest_tangent(const CohesiveLaws::CohesiveLaw<dim> &law)
{
  const double                        reach = 2. * law.figures().cutoff_opening;
  const unsigned int                  n     = 40;
  const CohesiveLaws::PointState<dim> intact;
  CohesiveLaws::PointState<dim>       trial;
  CohesiveLaws::Response<dim>         response;
  double                              stiffest = 0.;
  for (unsigned int i = 0; i <= n; ++i)
    for (unsigned int j = 0; j <= n; ++j)
      {
        dealii::Tensor<1, dim> jump;
        jump[0] = reach * (2. * i / n - 1.);
        jump[1] = reach * j / n;
        law.evaluate(jump, intact, trial, response);
        for (unsigned int r = 0; r < dim; ++r)
          {
            double row = 0.;
            for (unsigned int c = 0; c < dim; ++c)
              row += std::abs(response.tangent[r][c]);
            stiffest = std::max(stiffest, row);
          }
      }
  return stiffest;
}

/// An estimate to six significant digits. The Lanczos values differ between partitions in
/// their last digits (the bottom of the spectrum converges slowly, to 1e-12 or so); the step,
/// the ramp and the damping follow these figures, and a run on any number of ranks must
/// take the same steps.
double
rounded(const double value)
{
  if (!(value > 0.))
    return value;
  const double scale = std::pow(10., std::floor(std::log10(value)) - 5.);
  return std::round(value / scale) * scale;
}

/// The extreme eigenvalues of M^-1 `matrix` on the free dofs.
std::pair<double, double>
extreme_eigenvalues(const dealii::TrilinosWrappers::SparseMatrix &matrix,
                    const VectorType                             &inverse_mass,
                    const VectorType                             &free,
                    const VectorType                             &rhs)
{
  VectorType solution(rhs);
  solution = 0.;
  FreeDofOperator   op{matrix, free, VectorType(rhs)};
  const InverseMass preconditioner{inverse_mass};
  // Lanczos finds the top of the spectrum in a few dozen steps; the bottom needs CG to
  // converge, which it does for the sizes explicit runs are made on.
  dealii::SolverControl        control(std::min<dealii::types::global_dof_index>(rhs.size(), 1000),
                                1e-10 * rhs.l2_norm(),
                                false,
                                false);
  dealii::SolverCG<VectorType> cg(control);
  std::vector<double>          eigenvalues;
  cg.connect_eigenvalues_slot(
      [&eigenvalues](const std::vector<double> &values) { eigenvalues = values; });
  try
    {
      cg.solve(op, solution, rhs, preconditioner);
    }
  catch (const dealii::SolverControl::NoConvergence &)
    {
      // The estimates of the iterations done are what is wanted.
    }
  AssertThrow(!eigenvalues.empty(),
              dealii::ExcMessage("internal: no eigenvalue estimate of the explicit operator"));
  return {*std::min_element(eigenvalues.begin(), eigenvalues.end()),
          *std::max_element(eigenvalues.begin(), eigenvalues.end())};
}
} // namespace

template <int dim>
FrequencyEstimate
estimate_frequencies(DGModel<dim> &model, const typename DGModel<dim>::VectorType &inverse_mass)
{
  FrequencyEstimate estimate;

  VectorType free, rhs;
  model.initialize_vector(free);
  model.initialize_vector(rhs);
  for (const auto index : model.locally_owned_dofs())
    if (inverse_mass[index] > 0.)
      {
        free[index] = 1.;
        rhs[index]  = pseudo_random(index) / inverse_mass[index];
      }
  free.compress(dealii::VectorOperation::insert);
  rhs.compress(dealii::VectorOperation::insert);

  estimate.highest_bulk =
      rounded(std::sqrt(extreme_eigenvalues(model.bulk_matrix(), inverse_mass, free, rhs).second));

  // The faces' tangent at the unloaded state carries the initial normal stiffness k0 on
  // the normal jumps; scaled to the stiffest tangent it bounds the faces in compression.
  const CohesiveLaws::CohesiveLaw<dim> &law = model.cohesive_law();
  estimate.interface_stiffness              = stiffest_tangent(law);
  estimate.interface_factor =
      std::max(1., estimate.interface_stiffness / law.figures().initial_normal_stiffness);
  dealii::TrilinosWrappers::SparseMatrix stiffest;
  stiffest.reinit(model.bulk_matrix());
  stiffest.copy_from(model.bulk_matrix());
  CohesiveInterface<dim>    &interface = model.interface();
  const double               factor    = estimate.interface_factor;
  dealii::FullMatrix<double> scaled;
  interface.evaluate([](const dealii::types::global_dof_index) { return 0.; },
                     true,
                     [&](const unsigned int face,
                         const dealii::Vector<double> &,
                         const dealii::FullMatrix<double> &local_tangent) {
                       scaled.reinit(local_tangent.m(), local_tangent.n());
                       scaled.add(factor, local_tangent);
                       stiffest.add(interface.dofs_of_face(face), scaled);
                     });
  interface.reset_trial();
  stiffest.compress(dealii::VectorOperation::add);

  const auto [lowest, highest] = extreme_eigenvalues(stiffest, inverse_mass, free, rhs);
  estimate.highest             = rounded(std::sqrt(highest));
  estimate.lowest              = rounded(std::sqrt(std::max(lowest, 0.)));
  return estimate;
}

template FrequencyEstimate
estimate_frequencies<2>(DGModel<2> &, const DGModel<2>::VectorType &);
template FrequencyEstimate
estimate_frequencies<3>(DGModel<3> &, const DGModel<3>::VectorType &);
} // namespace ljcz
