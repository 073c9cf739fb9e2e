#ifndef ljcz_solver_state_figures_h
#define ljcz_solver_state_figures_h

#include <vector>

namespace ljcz
{
/// The figures of one converged state, per the scene's thickness in 2D. The force and
/// peak are those of the current stage's load.
struct StateFigures
{
  double load_factor          = 0.;
  double displacement         = 0.;
  double force                = 0.;
  double crack_ratio          = 0.;
  double work_external        = 0.;
  double energy_elastic       = 0.;
  double energy_interface     = 0.;
  double dissipation_cohesive = 0.;
  double dissipation_friction = 0.;
  /// The dashpots' work (Path following/Viscous stabilisation).
  double dissipation_stabilisation = 0.;

  /// Stored and dissipated energy: what the external work went into.
  double
  energy_accounted() const
  {
    return energy_elastic + energy_interface + dissipation_cohesive + dissipation_friction +
           dissipation_stabilisation;
  }
};

/// The largest |force| of the current stage and the state where it occurred.
struct PeakRecord
{
  double force        = 0.;
  double displacement = 0.;
  /// The force conjugate to every load factor there (N, per thickness in 2D; for a
  /// traction load the total applied force).
  std::vector<double> forces;

  template <class Archive>
  void
  serialize(Archive &archive)
  {
    archive &force &displacement &forces;
  }
};
} // namespace ljcz

#endif
