#include <ljcz/base/binary_archive.h>
#include <ljcz/base/number_text.h>
#include <ljcz/model/lumped_mass.h>
#include <ljcz/output/run_summary.h>
#include <ljcz/solver/explicit_solver.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

namespace ljcz
{
namespace
{
std::string
plain(const double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

/// a . b, the owned part summed in extended precision: a sum of double rounding would
/// depend on how the dofs are split between the ranks, and history rows must not.
double
partition_independent_dot(const dealii::TrilinosWrappers::MPI::Vector &a,
                          const dealii::TrilinosWrappers::MPI::Vector &b,
                          const MPI_Comm                               communicator)
{
  long double sum = 0.;
  for (unsigned int i = 0; i < a.locally_owned_size(); ++i)
    sum += static_cast<long double>(a.begin()[i]) * b.begin()[i];
  return dealii::Utilities::MPI::sum(static_cast<double>(sum), communicator);
}

/// The servo moves its load by this fraction of the force error per step, measured on the
/// load's own stiffness g . K g (the response before the body around it follows): slow
/// against the dynamics of the body, fast against the loading.
constexpr double servo_gain = 0.1;
} // namespace

template <int dim>
ExplicitSolver<dim>::ExplicitSolver(DGModel<dim>           &model,
                                    const SolverParameters &parameters,
                                    const double            stop_force_fraction,
                                    const std::string      &output_directory,
                                    const OutputSchedule   &schedule,
                                    const FieldEncoding    &encoding,
                                    const dealii::Timer    &run_clock)
    : dg(model), parameters(parameters), stop_force_fraction(stop_force_fraction), frames(schedule),
      thickness(dim == 2 ? dg.description().thickness : 1.), clock(run_clock),
      pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(dg.communicator()) == 0),
      timers(dg.communicator(), pcout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times),
      history(output_directory + "/history.csv",
              history_load_columns(dg),
              history_measure_names(dg),
              dg.communicator(),
              pcout,
              {"energy_kinetic", "dissipation_damping"}),
      fields(dg, output_directory, encoding)
{
  dealii::TimerOutput::Scope scope(timers, "setup (mass, time step)");
  for (VectorType *vector : {&x,
                             &u,
                             &velocity,
                             &bulk_force,
                             &cohesive_force,
                             &internal_force,
                             &inverse_mass,
                             &external_force})
    dg.initialize_vector(*vector);
  dg.initialize_vector(u_ghosted, true);
  const Epetra_BlockMap &relevant = u_ghosted.trilinos_vector().Map();
  ghost_import = std::make_unique<Epetra_Import>(relevant, u.trilinos_vector().Map());
  // Cohesive faces on a partition boundary add into the neighbour's dofs: summed there.
  relevant_force = std::make_unique<Epetra_Vector>(relevant);
  force_export   = std::make_unique<Epetra_Export>(relevant, u.trilinos_vector().Map());
  const CohesiveInterface<dim> &interface = dg.interface();
  face_dof_positions.reserve(interface.n_faces() * interface.dofs_per_face());
  for (unsigned int face = 0; face < interface.n_faces(); ++face)
    for (const dealii::types::global_dof_index dof : interface.dofs_of_face(face))
      {
        face_dof_positions.push_back(
            relevant.LID(static_cast<dealii::TrilinosWrappers::types::int_type>(dof)));
        Assert(face_dof_positions.back() >= 0, dealii::ExcInternalError());
      }

  assemble_lumped_mass(dg, dg.material().density * parameters.mass_scaling, mass);
  for (unsigned int i = 0; i < mass.locally_owned_size(); ++i)
    inverse_mass.begin()[i] = mass.begin()[i] > 0. ? 1. / mass.begin()[i] : 0.;
  for (const ConstrainedDof &dof : dg.constrained_dofs())
    inverse_mass[dof.index] = 0.;
  inverse_mass.compress(dealii::VectorOperation::insert);

  const unsigned int n_loads = dg.description().n_loads;
  loads.assign(n_loads, 0.);
  previous_loads.assign(n_loads, 0.);
  rates.assign(n_loads, 0.);
  conjugates.assign(n_loads, 0.);
  previous_conjugates.assign(n_loads, 0.);
  lift_stiffness.assign(n_loads, 0.);
  VectorType response;
  dg.initialize_vector(response);
  for (unsigned int k = 0; k < n_loads; ++k)
    if (dg.is_displacement_load(k))
      {
        dg.bulk_matrix().vmult(response, dg.lift(k));
        lift_stiffness[k] = dg.lift(k) * response;
      }

  frequencies = estimate_frequencies(dg, inverse_mass);
  // Local damping adds up to alpha |f| along the restoring force of the highest mode,
  // whose velocity reverses every step near the limit: it acts as a stiffness 1 + alpha
  // times the mode's (on the Mode-I block the limit fell from 1.0 to 0.72-0.75 of 2 /
  // omega_max with alpha = 0.8, 1 / sqrt(1.8) = 0.745).
  critical_step = frequencies.critical_time_step();
  if (parameters.damping == SolverParameters::Damping::local)
    critical_step /= std::sqrt(1. + parameters.damping_coefficient);
  dt        = parameters.time_step_factor * critical_step;
  ramp_time = parameters.velocity_ramp * 2. * M_PI / frequencies.lowest;
  if (parameters.damping == SolverParameters::Damping::mass_proportional)
    beta = 2. * parameters.damping_coefficient * frequencies.lowest;
  interface_area = dg.interface().totals(dg.communicator()).area;
  energy_floor   = 1e-12 *
                 std::max(dg.cohesive_law().nominal_inputs().mode_I_fracture_energy,
                          dg.cohesive_law().nominal_inputs().mode_II_fracture_energy) *
                 interface_area;

  const double total_mass = mass.l1_norm();
  pcout << "Explicit: lumped mass " << scientific(total_mass * thickness, 4) << " kg"
        << (parameters.mass_scaling != 1.
                ? " (mass scaling " + scientific(parameters.mass_scaling, 3) + ")"
                : std::string())
        << "; highest angular frequency " << scientific(frequencies.highest_bulk, 4)
        << " rad/s for the cells and bonded faces, " << scientific(frequencies.highest, 4)
        << " rad/s with the cohesive faces at the law's stiffest tangent "
        << scientific(frequencies.interface_stiffness, 3) << " Pa/m ("
        << scientific(frequencies.interface_factor, 3) << " k0); lowest "
        << scientific(frequencies.lowest, 4) << " rad/s" << std::endl
        << "Explicit: critical time step "
        << (parameters.damping == SolverParameters::Damping::local ? "2/(omega_max sqrt(1+alpha))"
                                                                   : "2/omega_max")
        << " = " << scientific(critical_step, 4) << " s, time step " << scientific(dt, 4)
        << " s (safety factor " << parameters.time_step_factor << "); loading velocity "
        << scientific(parameters.loading_velocity, 3) << " m/s, reached over "
        << scientific(ramp_time, 3) << " s; damping " << SolverParameters::name(parameters.damping);
  if (parameters.damping == SolverParameters::Damping::local)
    pcout << " (alpha " << parameters.damping_coefficient << ")";
  else if (parameters.damping == SolverParameters::Damping::mass_proportional)
    pcout << " (" << parameters.damping_coefficient << " of critical on the slowest mode: beta "
          << scientific(beta, 3) << " 1/s)";
  pcout << std::endl;
}

template <int dim>
bool
ExplicitSolver<dim>::run_stage(const LoadStage &stage)
{
  const unsigned int k = stage.load;
  AssertThrow(dg.is_displacement_load(k),
              dealii::ExcMessage("Solver/Type = explicit drives displacement loads only: stage '" +
                                 stage.name + "' drives a traction"));
  AssertThrow(!stage.has_servo() || (stage.servo_load < loads.size() && stage.servo_load != k &&
                                     dg.is_displacement_load(stage.servo_load)),
              dealii::ExcMessage("internal: a servo needs another, displacement load"));
  if (!std::exchange(resuming, false))
    {
      ++stages_started;
      stage_start_load = loads[k];
      stage_peak       = PeakRecord();
      frames.start_stage();
      stage_start_dissipation = dissipation_cohesive;
      stage_start_time        = time;
      pcout << "Stage '" << stage.name << "' (explicit, "
            << scientific(parameters.loading_velocity, 3) << " m/s)" << std::endl;
    }
  else
    pcout << "Stage '" << stage.name << "' (explicit), resumed after time step " << n_steps
          << std::endl;
  const double direction = stage.target >= stage_start_load ? 1. : -1.;

  dealii::TimerOutput::Scope scope(timers, "time steps");
  while (true)
    {
      if (const std::optional<bool> finished = stage_end(stage, direction))
        {
          if (n_steps != last_recorded_step)
            record(stage);
          return *finished;
        }
      advance(stage, direction);
      if (!stable())
        {
          stop_message =
              "the explicit run became unstable at time step " + std::to_string(n_steps) +
              " (t = " + scientific(time, 4) + " s, stage '" + stage.name +
              "'): its kinetic energy " + scientific(kinetic * thickness, 3) +
              " J exceeds ten times the work put in, " + scientific(work * thickness, 3) +
              " J; the time step " + scientific(dt, 4) + " s is " +
              plain(parameters.time_step_factor) +
              " x the critical step estimate: lower Solver/Explicit/Time step safety factor";
          return false;
        }
      note_peak(stage);
      if (n_steps % parameters.history_interval == 0)
        {
          record(stage);
          if (checkpoint_or_stop())
            return false;
        }
    }
}

template <int dim>
std::optional<bool>
ExplicitSolver<dim>::stage_end(const LoadStage &stage, const double direction)
{
  const double force = std::abs(conjugates[stage.load]) * thickness;
  if (stage.until_separation && crack_ratio >= 1. - 1e-12)
    {
      stop_message = "complete separation (crack ratio 1)";
      return true;
    }
  if (direction * (stage.target - loads[stage.load]) <=
      1e-12 * std::max(1., std::abs(stage.target)))
    {
      stop_message = "stage '" + stage.name + "' reached its target load";
      return true;
    }
  // Past the peak means past the failure of some cohesive point: the force also rings
  // below its running maximum while the loading starts.
  if (stop_force_fraction > 0. && dissipation_cohesive > stage_start_dissipation &&
      force <= stop_force_fraction * stage_peak.force)
    {
      stop_message = "the force fell below " + scientific(stop_force_fraction, 2) +
                     " of its peak after the peak";
      return true;
    }
  if (std::isfinite(stage.target_force) && force >= std::abs(stage.target_force) * (1. - 1e-6))
    {
      stop_message = "stage '" + stage.name + "' reached its target force";
      return true;
    }
  if (n_steps >= parameters.maximum_time_steps)
    {
      stop_message = "stopped at the step limit (Solver/Explicit/Maximum time steps = " +
                     std::to_string(parameters.maximum_time_steps) + ")";
      return false;
    }
  return {};
}

template <int dim>
void
ExplicitSolver<dim>::advance(const LoadStage &stage, const double direction)
{
  const unsigned int k = stage.load;
  std::fill(rates.begin(), rates.end(), 0.);
  // A velocity switched on at once sends a stress wave rho c v through the body, which
  // the reactions and the interface see on top of the quasi-static response; rising
  // smoothly (3 s^2 - 2 s^3) over the ramp it does not.
  const double ramp  = ramp_time > 0. ? std::min((time - stage_start_time) / ramp_time, 1.) : 1.;
  const double speed = parameters.loading_velocity * ramp * ramp * (3. - 2. * ramp);
  rates[k]           = direction * std::min(speed, std::abs(stage.target - loads[k]) / dt);
  if (stage.has_servo())
    {
      const unsigned int s = stage.servo_load;
      rates[s] =
          servo_gain * (stage.servo_force / thickness - conjugates[s]) / (lift_stiffness[s] * dt);
    }

  x.add(dt, velocity);
  previous_loads      = loads;
  previous_conjugates = conjugates;
  for (unsigned int j = 0; j < loads.size(); ++j)
    loads[j] += dt * rates[j];
  time += dt;
  ++n_steps;
  evaluate_and_accelerate();
}

template <int dim>
void
ExplicitSolver<dim>::note_peak(const LoadStage &stage)
{
  const unsigned int k     = stage.load;
  const double       force = std::abs(conjugates[k]) * thickness;
  if (force > stage_peak.force)
    {
      stage_peak.force        = force;
      stage_peak.displacement = loads[k];
      stage_peak.forces.resize(loads.size());
      for (unsigned int j = 0; j < loads.size(); ++j)
        stage_peak.forces[j] =
            (dg.is_displacement_load(j) ? conjugates[j] : loads[j] * dg.traction_area(j)) *
            thickness;
    }
}

template <int dim>
void
ExplicitSolver<dim>::update_displacement()
{
  u              = x;
  external_force = 0.;
  for (unsigned int k = 0; k < loads.size(); ++k)
    if (dg.is_displacement_load(k))
      u.add(loads[k], dg.lift(k));
    else
      external_force.add(loads[k], dg.traction_load(k));
  // The ghost update through one importer made once (assigning the vectors builds one
  // every time: 8 % of a step on the Mode-I block).
  u_ghosted.trilinos_vector().Import(u.trilinos_vector(), *ghost_import, Insert);
  dg.bulk_matrix().vmult(bulk_force, u);
}

template <int dim>
void
ExplicitSolver<dim>::evaluate_and_accelerate()
{
  const unsigned int n_loads = loads.size();
  update_displacement();

  CohesiveInterface<dim> &interface = dg.interface();
  const unsigned int      n_fd      = interface.dofs_per_face();
  const double           *values    = u_ghosted.trilinos_vector()[0];
  double                 *forces    = relevant_force->Values();
  relevant_force->PutScalar(0.);
  interface.evaluate(
      [&](const unsigned int face, const unsigned int j) {
        return values[face_dof_positions[face * n_fd + j]];
      },
      false,
      [&](const unsigned int            face,
          const dealii::Vector<double> &local_residual,
          const dealii::FullMatrix<double> &) {
        const int *positions = &face_dof_positions[face * n_fd];
        for (unsigned int j = 0; j < n_fd; ++j)
          forces[positions[j]] += local_residual[j];
      });
  cohesive_force = 0.;
  cohesive_force.trilinos_vector().Export(*relevant_force, *force_export, Add);
  interface.commit();
  internal_force = bulk_force;
  internal_force += cohesive_force;

  // Local sums, reduced in one call: the conjugates, the kinetic energy, the damping power
  // and the interface's broken area and cohesive dissipation.
  // Summed in extended precision, as in partition_independent_dot.
  std::vector<long double> local(n_loads + 4, 0.);
  const unsigned int       n_local = x.locally_owned_size();
  const double            *f       = internal_force.begin();
  for (unsigned int k = 0; k < n_loads; ++k)
    {
      const double *g = dg.is_displacement_load(k) ? dg.lift(k).begin() : u.begin();
      const double *w = dg.is_displacement_load(k) ? f : dg.traction_load(k).begin();
      for (unsigned int i = 0; i < n_local; ++i)
        local[k] += static_cast<long double>(g[i]) * w[i];
    }

  using Damping       = SolverParameters::Damping;
  const double  alpha = parameters.damping == Damping::local ? parameters.damping_coefficient : 0.;
  const double  b     = 0.5 * beta * dt;
  const double *m     = mass.begin();
  const double *m_inv = inverse_mass.begin();
  const double *f_ext = external_force.begin();
  double       *v     = velocity.begin();
  long double   kinetic_sum = 0., damping_power = 0.;
  for (unsigned int i = 0; i < n_local; ++i)
    {
      if (m_inv[i] == 0.)
        continue;
      const double r   = f_ext[i] - f[i];
      const double old = v[i];
      if (alpha > 0.)
        {
          const double damping = alpha * std::abs(r) * ((old > 0.) - (old < 0.));
          v[i]                 = old + dt * m_inv[i] * (r - damping);
          damping_power += damping * 0.5 * (old + v[i]);
        }
      else
        v[i] = ((1. - b) * old + dt * m_inv[i] * r) / (1. + b);
      const double mean = 0.5 * (old + v[i]);
      kinetic_sum += 0.5 * m[i] * mean * mean;
      if (beta > 0.)
        damping_power += beta * m[i] * mean * mean;
    }
  const InterfaceTotals own = interface.totals(MPI_COMM_SELF);
  local[n_loads]            = kinetic_sum;
  local[n_loads + 1]        = damping_power;
  local[n_loads + 2]        = own.broken_area;
  local[n_loads + 3]        = own.dissipation_cohesive;
  std::vector<double> sums(local.begin(), local.end());
  dealii::Utilities::MPI::sum(sums, dg.communicator(), sums);

  for (unsigned int k = 0; k < n_loads; ++k)
    {
      conjugates[k] = sums[k];
      work += dg.is_displacement_load(k)
                  ? 0.5 * (previous_conjugates[k] + conjugates[k]) * (loads[k] - previous_loads[k])
                  : 0.5 * (previous_loads[k] + loads[k]) * (conjugates[k] - previous_conjugates[k]);
    }
  kinetic = sums[n_loads];
  damping_work += dt * sums[n_loads + 1];
  crack_ratio          = interface_area > 0. ? sums[n_loads + 2] / interface_area : 0.;
  dissipation_cohesive = sums[n_loads + 3];
}

template <int dim>
bool
ExplicitSolver<dim>::stable() const
{
  for (const double conjugate : conjugates)
    if (!std::isfinite(conjugate))
      return false;
  return std::isfinite(kinetic) && kinetic <= 10. * (std::abs(work) + energy_floor);
}

template <int dim>
void
ExplicitSolver<dim>::record(const LoadStage &stage)
{
  const unsigned int    k      = stage.load;
  const InterfaceTotals totals = dg.interface().totals(dg.communicator());
  figures.load_factor          = loads[k];
  figures.displacement         = loads[k];
  figures.force                = conjugates[k] * thickness;
  figures.crack_ratio          = totals.area > 0. ? totals.broken_area / totals.area : 0.;
  figures.work_external        = work * thickness;
  figures.energy_elastic =
      0.5 * partition_independent_dot(u, bulk_force, dg.communicator()) * thickness;
  figures.energy_interface     = totals.stored_energy * thickness;
  figures.dissipation_cohesive = totals.dissipation_cohesive * thickness;
  figures.dissipation_friction = totals.dissipation_friction * thickness;

  HistoryRow row;
  row.step    = n_steps;
  row.time    = time;
  row.wall    = clock.wall_time();
  row.figures = figures;
  for (unsigned int j = 0; j < loads.size(); ++j)
    row.load_columns.insert(row.load_columns.end(),
                            {loads[j],
                             dg.is_displacement_load(j) ? conjugates[j] * thickness
                                                        : conjugates[j] / dg.traction_area(j)});
  for (unsigned int m = 0; m < dg.description().measures.size(); ++m)
    row.measures.push_back(dg.measure_functional(m) * u);
  row.extras = {kinetic * thickness, damping_work * thickness};
  history.write(row);
  last_recorded_step = n_steps;
  recorded_time      = time;
  recorded_kinetic   = row.extras[0];
  recorded_damping   = row.extras[1];

  std::ostringstream line;
  line << "  step " << std::setw(9) << n_steps << "  t " << scientific(time, 4) << "  load "
       << scientific(loads[k], 4) << "  force " << scientific(figures.force, 4) << "  crack "
       << std::fixed << std::setprecision(3) << figures.crack_ratio << "  kinetic "
       << scientific(kinetic * thickness, 2) << " J";
  pcout << line.str() << std::endl;

  // The scene sees the recorded rows as the quasi-static solver's steps; the peak of the
  // time steps between two rows is noted, but the row nearest it stands for it.
  const bool at_peak = std::abs(figures.force) >= stage_peak.force;
  if (dg.description().after_step)
    dg.description().after_step(at_peak, figures.force, figures.displacement);
  ++n_rows;
  if (const auto frame = frames.frame_after({n_rows, figures.force, figures.crack_ratio, at_peak}))
    write_frame(*frame);
}

template <int dim>
bool
ExplicitSolver<dim>::checkpoint_or_stop()
{
  const std::string message = ljcz::checkpoint_or_stop(
      checkpoints,
      n_steps,
      clock.wall_time(),
      dg.communicator(),
      timers,
      [this]() {
        BinaryWriter archive;
        serialize(archive);
        return archive.bytes();
      },
      "at time step " + std::to_string(n_steps));
  if (message.empty())
    return false;
  stop_message = message;
  return true;
}

template <int dim>
template <class Archive>
void
ExplicitSolver<dim>::serialize(Archive &archive)
{
  // A mesh rebuilt from the prm must be the one the state belongs to, on every rank.
  const std::uint64_t fingerprint = mesh_fingerprint(dg);
  std::uint64_t       stored      = fingerprint;

  archive &stored;
  AssertThrow(dealii::Utilities::MPI::min(stored == fingerprint ? 1 : 0, dg.communicator()) == 1,
              dealii::ExcMessage("Checkpoint/Resume = true: the mesh built from the prm is not "
                                 "the checkpoint's (its dofs, cells or partition differ)"));

  // Locally owned values: the layout is the mesh's, checked above.
  for (VectorType *vector : {&x, &velocity})
    {
      std::vector<double> values(vector->begin(), vector->end());

      archive &values;
      if constexpr (Archive::loading)
        {
          AssertThrow(values.size() == vector->locally_owned_size(),
                      dealii::ExcMessage("a checkpoint's displacement has another size"));
          std::copy(values.begin(), values.end(), vector->begin());
        }
    }

  // The step and its estimates as the run began with them: a restart goes on with the
  // very same numbers even if the estimate came out differently in its last bit.
  archive &frequencies &critical_step &dt &ramp_time &beta;
  archive &loads &previous_loads &conjugates &previous_conjugates &time &work &kinetic &damping_work
      &crack_ratio &dissipation_cohesive;
  archive &stages_started &stage_start_load &stage_start_dissipation &stage_start_time &stage_peak
      &figures &recorded_time &recorded_kinetic &recorded_damping &last_recorded_step &n_steps
          &n_rows &stop_message;

  CohesiveInterface<dim> &points = dg.interface();

  archive &frames &fields &points &history;

  archive_scene_state(archive, dg.description());
}

template <int dim>
unsigned int
ExplicitSolver<dim>::resume(const std::string &state)
{
  BinaryReader archive(state);
  serialize(archive);
  AssertThrow(archive.at_end(), dealii::ExcMessage("a checkpoint holds more than a state"));
  // The displacement the last row was written from (a final frame may need it); the
  // velocity is the checkpoint's, the next step's evaluation overwrites the rest.
  update_displacement();
  resuming = true;
  pcout << "Resumed from the checkpoint after time step " << n_steps << std::endl;
  return stages_started - 1;
}

template <int dim>
void
ExplicitSolver<dim>::write_fields()
{
  if (const auto frame = frames.final_frame())
    write_frame(*frame);
}

template <int dim>
void
ExplicitSolver<dim>::write_frame(const unsigned int frame)
{
  dealii::TimerOutput::Scope scope(timers, "output");
  fields.write(frame, time, u_ghosted);
}

template <int dim>
JsonObject
ExplicitSolver<dim>::summary(const std::string &scene, const bool converged) const
{
  const double balance = std::abs(figures.work_external - (figures.energy_accounted() +
                                                           recorded_kinetic + recorded_damping)) /
                         std::max(std::abs(figures.work_external), 1e-300);

  JsonObject json = run_summary(dg,
                                scene,
                                {converged, stop_message, n_steps, 0u, clock.wall_time()},
                                figures,
                                stage_peak,
                                balance);
  json.add("solver", "explicit")
      .add("energy_kinetic", recorded_kinetic)
      .add("dissipation_damping", recorded_damping)
      .add("time", recorded_time)
      .add("time_step", dt)
      .add("critical_time_step", critical_step)
      .add("time_step_safety_factor", parameters.time_step_factor)
      .add("highest_angular_frequency", frequencies.highest)
      .add("highest_angular_frequency_bulk", frequencies.highest_bulk)
      .add("lowest_angular_frequency", frequencies.lowest)
      .add("interface_stiffness_for_time_step", frequencies.interface_stiffness)
      .add("loading_velocity", parameters.loading_velocity)
      .add("velocity_ramp_time", ramp_time)
      .add("damping", SolverParameters::name(parameters.damping))
      .add("damping_coefficient", parameters.damping_coefficient)
      .add("mass_scaling", parameters.mass_scaling);

  json.add("timings", timings(timers));
  return json;
}

template class ExplicitSolver<2>;
template class ExplicitSolver<3>;
} // namespace ljcz
