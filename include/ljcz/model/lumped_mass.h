#ifndef ljcz_model_lumped_mass_h
#define ljcz_model_lumped_mass_h

#include <ljcz/model/dg_model.h>

namespace ljcz
{
/**
 * The diagonal (lumped) mass of the DG space, one entry per dof, for explicit time
 * integration. Each cell's consistent mass is lumped by the diagonal scaling of Hinton,
 * Rock and Zienkiewicz (1976): per displacement component, the diagonal of the cell's mass
 * matrix rescaled to the cell's mass. For degree 1 this is the row-sum lumping; unlike the
 * row sum it stays positive for every degree and cell shape. The DG mass couples no two
 * cells, so each rank lumps its own cells without communication.
 *
 * `mass` gets the layout of DGModel::initialize_vector (owned dofs, no ghosts).
 */
template <int dim>
void
assemble_lumped_mass(const DGModel<dim>                &model,
                     double                             density,
                     typename DGModel<dim>::VectorType &mass);
} // namespace ljcz

#endif
