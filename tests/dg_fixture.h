#ifndef ljcz_tests_dg_fixture_h
#define ljcz_tests_dg_fixture_h

// A block [0, W] x [0, H] with an optional cohesive interface at y = H/2, for
// the solver tests: bottom on rollers (u_y = 0), left edge u_x = 0 (or
// clamped grips), top edge u_y = load factor.

#include <ljcz/laws/lennard_jones.h>
#include <ljcz/model/dg_model.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_generator.h>

#include <memory>

namespace ljcz::test
{
struct BlockOptions
{
  double       width = 1., height = 2.;
  unsigned int cells_x = 2, cells_y = 4;
  bool         cohesive_interface = true;
  bool         clamped            = false;
  double       youngs_modulus     = 10e9;
  double       poissons_ratio     = 0.;
  unsigned int degree             = 1;
};

inline std::shared_ptr<CohesiveLaws::ContactLayer<CohesiveLaws::LennardJones<2>>>
default_law(const double friction_angle = 0.)
{
  auto law = std::make_shared<CohesiveLaws::ContactLayer<CohesiveLaws::LennardJones<2>>>();
  law->initialize(CohesiveLaws::ContactParameters{friction_angle, 30., 1.},
                  1e6,
                  100.,
                  1000.,
                  CohesiveLaws::Calibration::exact);
  return law;
}

inline std::unique_ptr<DGModel<2>>
make_block(const BlockOptions &options, std::shared_ptr<const CohesiveLaws::CohesiveLaw<2>> law)
{
  ElasticMaterial material;
  material.youngs_modulus = options.youngs_modulus;
  material.poissons_ratio = options.poissons_ratio;
  DiscretizationParameters discretization;
  discretization.degree = options.degree;

  auto model = std::make_unique<DGModel<2>>(MPI_COMM_WORLD, material, law, discretization);
  dealii::GridGenerator::subdivided_hyper_rectangle(model->triangulation(),
                                                    {options.cells_x, options.cells_y},
                                                    dealii::Point<2>(),
                                                    dealii::Point<2>(options.width, options.height),
                                                    true);
  ModelDescription<2> description;
  const double        middle = 0.5 * options.height, tolerance = 1e-9 * options.height;
  const bool          cohesive = options.cohesive_interface;
  description.is_cohesive      = [=](const auto &cell, const unsigned int f) {
    return cohesive && std::abs(cell->face(f)->center()[1] - middle) < tolerance;
  };
  DirichletCondition<2> bottom, left, top;
  bottom.boundary_id    = 2;
  top.boundary_id       = 3;
  left.boundary_id      = 0;
  bottom.components     = {{options.clamped, true}};
  top.components        = {{options.clamped, true}};
  left.components       = {{true, false}};
  top.displacement[1]   = 1.;
  description.dirichlet = {bottom, top};
  if (!options.clamped)
    description.dirichlet.push_back(left);
  model->setup(description);
  return model;
}
} // namespace ljcz::test

#endif
