#ifndef ljcz_model_model_description_h
#define ljcz_model_model_description_h

#include <ljcz/laws/cohesive_law.h>
#include <ljcz/model/elastic_material.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ljcz
{
/**
 * A prescribed displacement, applied strongly to the DG dofs whose support
 * points lie on a boundary part (or at given points), scaled by one load factor.
 */
template <int dim> struct DirichletCondition
{
  /// The boundary part; ignored when `points` is not empty.
  dealii::types::boundary_id boundary_id = dealii::numbers::invalid_boundary_id;
  /// Constrain the dofs located at these points instead (e.g. corners).
  std::vector<dealii::Point<dim>> points;
  /// Which displacement components are prescribed.
  std::array<bool, dim> components{};
  /// Displacement per unit load factor, m.
  dealii::Tensor<1, dim> displacement;
  /// Index of the load factor that scales it.
  unsigned int load = 0;
};

/// A traction on a boundary part, scaled by one load factor.
template <int dim> struct TractionCondition
{
  dealii::types::boundary_id boundary_id = dealii::numbers::invalid_boundary_id;
  /// Traction per unit load factor, Pa.
  dealii::Tensor<1, dim> traction;
  unsigned int           load = 0;
};

/**
 * A linear measure of the displacement field: (u(second) - u(first)) . direction, each
 * point value taken in the cell that contains the point. A crack-mouth opening (CMOD)
 * or any other opening between two points; path following can prescribe its growth.
 */
template <int dim> struct PointMeasure
{
  /// Its history.csv column.
  std::string name;
  /// Where the user defined it (a prm subsection), for error messages.
  std::string            entry;
  dealii::Point<dim>     first, second;
  dealii::Tensor<1, dim> direction;
};

/**
 * What a scene hands to the solver besides the mesh: which interior faces
 * are cohesive (all others are bonded), the boundary conditions and the
 * number of independent load factors (one per loading stage).
 */
template <int dim> struct ModelDescription
{
  using CellIterator = typename dealii::Triangulation<dim>::active_cell_iterator;

  /// True for an interior face that carries the cohesive law.
  std::function<bool(const CellIterator &cell, unsigned int face_no)> is_cohesive;

  /// Cohesive faces with a law of their own: law_of(cell, face) = k > 0 gives them
  /// other_laws[k - 1], 0 the model's law. Unset: every cohesive face has the model's.
  std::function<unsigned int(const CellIterator &cell, unsigned int face_no)> law_of;
  std::vector<std::shared_ptr<const CohesiveLaws::CohesiveLaw<dim>>>          other_laws;

  /// Cells of these material ids are of this material instead of the model's.
  std::map<dealii::types::material_id, ElasticMaterial> materials;

  std::vector<DirichletCondition<dim>> dirichlet;
  std::vector<TractionCondition<dim>>  tractions;
  unsigned int                         n_loads = 1;
  /// Names of the load factors, for the history columns (e.g. "normal", "shear").
  std::vector<std::string> load_names;

  /// Measures recorded in history.csv and available to path following.
  std::vector<PointMeasure<dim>> measures;

  /// Out-of-plane thickness in 2D (m); reported forces and energies are per this thickness.
  double thickness = 1.;

  /// Called on every rank after each converged step, `new_peak` when the stage's force has
  /// just reached a new largest value, with the stage's force and displacement (history.csv's
  /// columns): a scene keeps what it needs of the states it passes.
  std::function<void(bool new_peak, double force, double displacement)> after_step;
  /// What after_step keeps, as bytes and back, for checkpoints (unset: nothing).
  std::function<std::string()>                  save_after_step;
  std::function<void(const std::string &bytes)> load_after_step;
};

/// A scene's after_step state through a solver's checkpoint archive (binary_archive.h),
/// written or read back as the archive goes.
template <class Archive, int dim>
void
archive_scene_state(Archive &archive, const ModelDescription<dim> &description)
{
  std::string state;
  if (!Archive::loading && description.save_after_step)
    state = description.save_after_step();
  archive &state;
  if (Archive::loading && description.load_after_step)
    description.load_after_step(state);
}
} // namespace ljcz

#endif
