/*
 * Probing one cohesive point, for the law tests: its response to a jump from a committed
 * state, and a drive along a polyline of jumps (the work done on the way by adaptive
 * quadrature, the stored energy and the state at the end).
 */
#ifndef ljcz_tests_law_probes_h
#define ljcz_tests_law_probes_h

#include <ljcz/laws/cohesive_law.h>

#include "numerics.h"

#include <vector>

namespace ljcz::test
{
/// The response at `jump` from the committed state `old`.
template <int dim>
CohesiveLaws::Response<dim>
evaluate(const CohesiveLaws::CohesiveLaw<dim> &law,
         const dealii::Tensor<1, dim>         &jump,
         const CohesiveLaws::PointState<dim>  &old)
{
  CohesiveLaws::PointState<dim> trial;
  CohesiveLaws::Response<dim>   response;
  law.evaluate(jump, old, trial, response);
  return response;
}

template <int dim> struct PathResult
{
  double                        work   = 0.; ///< path work by quadrature, segment-committed states
  double                        stored = 0.; ///< stored energy at the end
  CohesiveLaws::PointState<dim> state;       ///< committed at the end
};

/// Each segment between `corners` is monotone, so the state committed at its start is exact
/// along it; the quadrature converges to 1e-13 of `energy_scale` per segment (kinks and jumps
/// are bisected).
template <int dim>
PathResult<dim>
run_path(const CohesiveLaws::CohesiveLaw<dim>      &law,
         const std::vector<dealii::Tensor<1, dim>> &corners,
         const double                               energy_scale)
{
  PathResult<dim>               result;
  CohesiveLaws::PointState<dim> committed, trial;
  CohesiveLaws::Response<dim>   response;
  for (unsigned int k = 0; k + 1 < corners.size(); ++k)
    {
      const dealii::Tensor<1, dim> a = corners[k], step = corners[k + 1] - corners[k];
      result.work += integrate(
                         [&](const double t) {
                           law.evaluate(a + t * step, committed, trial, response);
                           return response.traction * step;
                         },
                         0.,
                         1.,
                         1e-13 * energy_scale)
                         .value;
      law.evaluate(corners[k + 1], committed, trial, response);
      committed = trial;
    }
  law.evaluate(corners.back(), committed, trial, response);
  result.stored = response.stored_energy;
  result.state  = committed;
  return result;
}
} // namespace ljcz::test

#endif
