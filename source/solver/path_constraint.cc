#include <ljcz/solver/path_constraint.h>

#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>

namespace ljcz
{
// The constraints only size the step: 1e-6 of the increment is plenty, and the terms
// they are made of carry round-off (the reactions to about 1e-10 of their size),
// which for the energy release is much larger than the increment itself.
namespace
{
constexpr double increment_fraction = 1e-6;
constexpr double roundoff_fraction  = 1e-10;
} // namespace

template <int dim, class VectorType>
ForceConstraint<dim, VectorType>::ForceConstraint(const unsigned int load,
                                                  const double       target,
                                                  const double       relative_tolerance)
    : PathConstraint<dim, VectorType>(load), target(target), relative_tolerance(relative_tolerance)
{
}

template <int dim, class VectorType>
double
ForceConstraint<dim, VectorType>::value(const System &system,
                                        const VectorType &,
                                        const std::vector<double> &) const
{
  return system.conjugate(this->bordered_load()) - target;
}

template <int dim, class VectorType>
double
ForceConstraint<dim, VectorType>::tolerance(const System &system,
                                            const VectorType &,
                                            const std::vector<double> &) const
{
  return relative_tolerance * std::abs(target) +
         roundoff_fraction * std::abs(system.conjugate(this->bordered_load()));
}

template <int dim, class VectorType>
void
ForceConstraint<dim, VectorType>::linearize(const System        &system,
                                            VectorType          &a,
                                            std::vector<double> &b) const
{
  system.conjugate_derivatives(this->bordered_load(), a, b);
}

template <int dim, class VectorType>
double
ForceConstraint<dim, VectorType>::scale() const
{
  return std::max(std::abs(target), 1e-300);
}

template <int dim, class VectorType>
MeasureConstraint<dim, VectorType>::MeasureConstraint(const unsigned int         load,
                                                      const VectorType          &a,
                                                      const std::vector<double> &b,
                                                      const double               start,
                                                      const double               increment)
    : PathConstraint<dim, VectorType>(load), gradient(a), load_weights(b), start(start),
      increment(increment)
{
}

template <int dim, class VectorType>
double
MeasureConstraint<dim, VectorType>::measure(const VectorType          &a,
                                            const std::vector<double> &b,
                                            const VectorType          &x,
                                            const std::vector<double> &loads)
{
  double value = a * x;
  for (unsigned int k = 0; k < b.size(); ++k)
    value += b[k] * loads[k];
  return value;
}

template <int dim, class VectorType>
double
MeasureConstraint<dim, VectorType>::value(const System &,
                                          const VectorType          &x,
                                          const std::vector<double> &loads) const
{
  return measure(gradient, load_weights, x, loads) - start - increment;
}

template <int dim, class VectorType>
double
MeasureConstraint<dim, VectorType>::tolerance(const System &,
                                              const VectorType          &x,
                                              const std::vector<double> &loads) const
{
  return increment_fraction * std::abs(increment) +
         roundoff_fraction * std::abs(measure(gradient, load_weights, x, loads));
}

template <int dim, class VectorType>
void
MeasureConstraint<dim, VectorType>::linearize(const System &,
                                              VectorType          &a,
                                              std::vector<double> &b) const
{
  a = gradient;
  b = load_weights;
}

template <int dim, class VectorType>
double
MeasureConstraint<dim, VectorType>::scale() const
{
  return std::abs(increment);
}

template <int dim, class VectorType>
EnergyReleaseConstraint<dim, VectorType>::EnergyReleaseConstraint(const unsigned int  load,
                                                                  const EnergyLedger &ledger,
                                                                  const double        increment)
    : PathConstraint<dim, VectorType>(load), ledger(ledger), increment(increment)
{
  ledger.pairs(ledger.committed_factors(), ledger.committed_conjugates(), start_P, start_Q);
}

template <int dim, class VectorType>
void
EnergyReleaseConstraint<dim, VectorType>::current_pairs(const System              &system,
                                                        const std::vector<double> &loads,
                                                        std::vector<double>       &P,
                                                        std::vector<double>       &Q) const
{
  std::vector<double> conjugates(loads.size());
  for (unsigned int j = 0; j < loads.size(); ++j)
    conjugates[j] = system.conjugate(j);
  ledger.pairs(loads, conjugates, P, Q);
}

template <int dim, class VectorType>
double
EnergyReleaseConstraint<dim, VectorType>::value(const System &system,
                                                const VectorType &,
                                                const std::vector<double> &loads) const
{
  std::vector<double> P, Q;
  current_pairs(system, loads, P, Q);
  return EnergyLedger::released(start_P, start_Q, P, Q) - increment;
}

template <int dim, class VectorType>
double
EnergyReleaseConstraint<dim, VectorType>::tolerance(const System &system,
                                                    const VectorType &,
                                                    const std::vector<double> &loads) const
{
  std::vector<double> P, Q;
  current_pairs(system, loads, P, Q);
  double magnitude = 0.;
  for (unsigned int j = 0; j < P.size(); ++j)
    magnitude += std::abs(start_Q[j] * P[j]) + std::abs(start_P[j] * Q[j]);
  return increment_fraction * std::abs(increment) + roundoff_fraction * magnitude;
}

template <int dim, class VectorType>
void
EnergyReleaseConstraint<dim, VectorType>::linearize(const System        &system,
                                                    VectorType          &a,
                                                    std::vector<double> &b) const
{
  // g = sum_j (Q0_j (P_j - P0_j) - P0_j (Q_j - Q0_j)) / 2 - increment; P_j is the load
  // factor (displacement loads) or the conjugate (tractions), Q_j the other one.
  b.assign(start_P.size(), 0.);
  a                            = 0.;
  VectorType          gradient = a;
  std::vector<double> d_conjugate;
  for (unsigned int j = 0; j < start_P.size(); ++j)
    {
      const double P0 = start_P[j], Q0 = start_Q[j];
      if (P0 == 0. && Q0 == 0.)
        continue;
      system.conjugate_derivatives(j, gradient, d_conjugate);
      const bool   displacement = ledger.is_displacement_load(j);
      const double by_conjugate = displacement ? -0.5 * P0 : 0.5 * Q0;
      const double by_factor    = displacement ? 0.5 * Q0 : -0.5 * P0;
      a.add(by_conjugate, gradient);
      for (unsigned int m = 0; m < b.size(); ++m)
        b[m] += by_conjugate * d_conjugate[m];
      b[j] += by_factor;
    }
}

template <int dim, class VectorType>
double
EnergyReleaseConstraint<dim, VectorType>::scale() const
{
  return std::abs(increment);
}

template <int dim, class VectorType>
DissipationConstraint<dim, VectorType>::DissipationConstraint(
    const unsigned int            load,
    const CohesiveInterface<dim> &interface,
    const MPI_Comm                communicator,
    const double                  increment)
    : PathConstraint<dim, VectorType>(load), interface(interface), communicator(communicator),
      increment(increment)
{
}

template <int dim, class VectorType>
double
DissipationConstraint<dim, VectorType>::value(const System &,
                                              const VectorType &,
                                              const std::vector<double> &) const
{
  return interface.dissipation_since_commit(communicator) - increment;
}

template <int dim, class VectorType>
double
DissipationConstraint<dim, VectorType>::tolerance(const System &,
                                                  const VectorType &,
                                                  const std::vector<double> &) const
{
  return increment_fraction * std::abs(increment);
}

template <int dim, class VectorType>
void
DissipationConstraint<dim, VectorType>::linearize(const System        &system,
                                                  VectorType          &a,
                                                  std::vector<double> &b) const
{
  system.dissipation_functional(a, b);
}

template <int dim, class VectorType>
double
DissipationConstraint<dim, VectorType>::scale() const
{
  return std::abs(increment);
}

#define LJCZ_INSTANTIATE(dim, Vector)                                                              \
  template class ForceConstraint<dim, Vector>;                                                     \
  template class MeasureConstraint<dim, Vector>;                                                   \
  template class EnergyReleaseConstraint<dim, Vector>;                                             \
  template class DissipationConstraint<dim, Vector>;
LJCZ_INSTANTIATE(2, dealii::Vector<double>)
LJCZ_INSTANTIATE(3, dealii::Vector<double>)
LJCZ_INSTANTIATE(2, dealii::TrilinosWrappers::MPI::Vector)
LJCZ_INSTANTIATE(3, dealii::TrilinosWrappers::MPI::Vector)
#undef LJCZ_INSTANTIATE
} // namespace ljcz
