#ifndef ljcz_solver_path_constraint_h
#define ljcz_solver_path_constraint_h

#include <ljcz/solver/energy_ledger.h>
#include <ljcz/solver/equilibrium_system.h>

#include <vector>

namespace ljcz
{
/**
 * A constraint g(x, lambda) = 0 that makes one load factor an unknown of a step:
 * path following (arc-length in the broad sense) replaces "the load factor is
 * prescribed" by one of these. Newton borders the equilibrium equations with it.
 * Values are taken at the system's last evaluation, at (x, loads).
 */
template <int dim, class VectorType> class PathConstraint
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  explicit PathConstraint(const unsigned int bordered_load) : load(bordered_load)
  {
  }

  virtual ~PathConstraint() = default;

  /// The load factor that is an unknown of the step.
  unsigned int
  bordered_load() const
  {
    return load;
  }

  virtual double
  value(const System &system, const VectorType &x, const std::vector<double> &loads) const = 0;

  /// |g| at or below which the constraint is met.
  virtual double
  tolerance(const System &system, const VectorType &x, const std::vector<double> &loads) const = 0;

  /// The linearisation g + a . dx + b . dlambda at the last tangent evaluation.
  virtual void
  linearize(const System &system, VectorType &a, std::vector<double> &b) const = 0;

  /// The size of g that counts as large in the line search's merit function.
  virtual double
  scale() const = 0;

private:
  unsigned int load;
};

/**
 * The conjugate force of a displacement load held at a target: a servo, e.g. a rigid
 * platen that keeps its normal force while the specimen is sheared.
 */
template <int dim, class VectorType> class ForceConstraint : public PathConstraint<dim, VectorType>
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  /// `target` per the thickness in 2D, like the conjugates; `relative_tolerance` that
  /// of Newton's residual.
  ForceConstraint(unsigned int load, double target, double relative_tolerance);

  double
  value(const System &system, const VectorType &x, const std::vector<double> &loads) const override;
  double
  tolerance(const System              &system,
            const VectorType          &x,
            const std::vector<double> &loads) const override;
  void
  linearize(const System &system, VectorType &a, std::vector<double> &b) const override;
  double
  scale() const override;

private:
  double target, relative_tolerance;
};

/**
 * A linear measure of the displacement, a . x + b . lambda, grows by the increment
 * over the step (indirect displacement control): the opening or slip of one cohesive
 * point, or a two-point measure such as a CMOD.
 */
template <int dim, class VectorType>
class MeasureConstraint : public PathConstraint<dim, VectorType>
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  /// The measure a . x + b . lambda, its value at the step start and its increment.
  MeasureConstraint(unsigned int               load,
                    const VectorType          &a,
                    const std::vector<double> &b,
                    double                     start,
                    double                     increment);

  double
  value(const System &system, const VectorType &x, const std::vector<double> &loads) const override;
  double
  tolerance(const System              &system,
            const VectorType          &x,
            const std::vector<double> &loads) const override;
  void
  linearize(const System &system, VectorType &a, std::vector<double> &b) const override;
  double
  scale() const override;

  /// a . x + b . lambda.
  static double
  measure(const VectorType          &a,
          const std::vector<double> &b,
          const VectorType          &x,
          const std::vector<double> &loads);

private:
  VectorType          gradient;
  std::vector<double> load_weights;
  double              start, increment;
};

/**
 * The energy the step releases, (Q0 dP - P0 dQ) / 2 summed over the load factors,
 * equals the increment (dissipation-based arc-length: Gutierrez 2004; Verhoosel,
 * Remmers and Gutierrez 2009). It passes snap-backs in load and displacement alike.
 */
template <int dim, class VectorType>
class EnergyReleaseConstraint : public PathConstraint<dim, VectorType>
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  /// The step starts from the ledger's committed state; `increment` per the thickness.
  EnergyReleaseConstraint(unsigned int load, const EnergyLedger &ledger, double increment);

  double
  value(const System &system, const VectorType &x, const std::vector<double> &loads) const override;
  double
  tolerance(const System              &system,
            const VectorType          &x,
            const std::vector<double> &loads) const override;
  void
  linearize(const System &system, VectorType &a, std::vector<double> &b) const override;
  double
  scale() const override;

private:
  /// P and Q at the last evaluation.
  void
  current_pairs(const System              &system,
                const std::vector<double> &loads,
                std::vector<double>       &P,
                std::vector<double>       &Q) const;

  const EnergyLedger &ledger;
  std::vector<double> start_P, start_Q;
  double              increment;
};

/**
 * The energy the interface dissipates over the step, as its laws count it (cohesive and
 * friction), equals the increment. Where the faces are nonlinear before their peak, the
 * release of EnergyReleaseConstraint counts recoverable energy too, and an elastic
 * unloading of the whole body meets it: this one only a step that breaks or slides
 * faces does.
 */
template <int dim, class VectorType>
class DissipationConstraint : public PathConstraint<dim, VectorType>
{
public:
  using System = EquilibriumSystem<dim, VectorType>;

  /// `increment` per the thickness.
  DissipationConstraint(unsigned int                  load,
                        const CohesiveInterface<dim> &interface,
                        MPI_Comm                      communicator,
                        double                        increment);

  double
  value(const System &system, const VectorType &x, const std::vector<double> &loads) const override;
  double
  tolerance(const System              &system,
            const VectorType          &x,
            const std::vector<double> &loads) const override;
  void
  linearize(const System &system, VectorType &a, std::vector<double> &b) const override;
  double
  scale() const override;

private:
  const CohesiveInterface<dim> &interface;
  MPI_Comm                      communicator;
  double                        increment;
};
} // namespace ljcz

#endif
