#include <ljcz/solver/mumps_schur.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <dmumps_c.h>

#include <string>

namespace ljcz
{
struct MumpsSchur::Data
{
  DMUMPS_STRUC_C      id;
  std::vector<int>    rows, columns, schur;
  std::vector<double> values, complement;
  bool                factorized = false;
  /// What the last failed MUMPS call said (rank 0), for every rank to throw.
  std::string failure;
};

namespace
{
int &
icntl(DMUMPS_STRUC_C &id, const int i)
{
  return id.icntl[i - 1];
}
} // namespace

MumpsSchur::MumpsSchur(MPI_Comm communicator)
    : communicator(communicator), rank(dealii::Utilities::MPI::this_mpi_process(communicator)),
      data(std::make_unique<Data>())
{
  MPI_Comm_split(communicator, rank == 0 ? 0 : MPI_UNDEFINED, 0, &solver_communicator);
  if (rank == 0)
    initialize(1);
}

void
MumpsSchur::initialize(const int symmetry)
{
  DMUMPS_STRUC_C &id = data->id;
  id.comm_fortran    = static_cast<MUMPS_INT>(MPI_Comm_c2f(solver_communicator));
  id.par             = 1;
  id.sym             = symmetry;
  run(-1);
  icntl(id, 1) = -1;
  icntl(id, 2) = -1;
  icntl(id, 3) = -1;
  icntl(id, 4) = 0;
}

MumpsSchur::~MumpsSchur()
{
  if (rank == 0)
    {
      data->id.job = -2;
      dmumps_c(&data->id);
      MPI_Comm_free(&solver_communicator);
    }
}

void
MumpsSchur::run(const int job)
{
  data->id.job = job;
  dmumps_c(&data->id);
  if (data->id.infog[0] < 0)
    data->failure = "MUMPS failed (job " + std::to_string(job) +
                    ", INFOG(1) = " + std::to_string(data->id.infog[0]) +
                    ", INFOG(2) = " + std::to_string(data->id.infog[1]) + ")";
  AssertThrow(data->id.infog[0] >= 0, dealii::ExcMessage(data->failure));
}

void
MumpsSchur::share_failure()
{
  data->failure = dealii::Utilities::MPI::broadcast(communicator, data->failure, 0);
  AssertThrow(data->failure.empty(), dealii::ExcMessage(data->failure));
}

std::vector<double>
MumpsSchur::factorize(const unsigned int         n,
                      const std::vector<int>    &rows,
                      const std::vector<int>    &columns,
                      const std::vector<double> &values,
                      const std::vector<int>    &schur)
{
  std::vector<double> complement;
  if (rank == 0)
    try
      {
        try
          {
            complement = factorize_once(n, rows, columns, values, schur);
          }
        catch (const dealii::ExceptionBase &)
          {
            // Not positive definite after all (a part held by nothing): general LU.
            data->id.job = -2;
            dmumps_c(&data->id);
            data->failure.clear();
            initialize(0);
            complement = factorize_once(n, rows, columns, values, schur);
          }
      }
    catch (const dealii::ExceptionBase &)
      {
        // data->failure says why; every rank throws it below.
      }
  share_failure();
  return complement;
}

std::vector<double>
MumpsSchur::factorize_once(const unsigned int         n,
                           const std::vector<int>    &rows,
                           const std::vector<int>    &columns,
                           const std::vector<double> &values,
                           const std::vector<int>    &schur)
{
  DMUMPS_STRUC_C &id = data->id;
  data->rows.clear();
  data->columns.clear();
  data->values.clear();
  for (unsigned int k = 0; k < rows.size(); ++k)
    if (id.sym == 0 || rows[k] >= columns[k])
      {
        data->rows.push_back(rows[k] + 1);
        data->columns.push_back(columns[k] + 1);
        data->values.push_back(values[k]);
      }
  data->schur.resize(schur.size());
  for (unsigned int k = 0; k < schur.size(); ++k)
    data->schur[k] = schur[k] + 1;
  data->complement.assign(schur.size() * schur.size(), 0.);

  id.n             = n;
  id.nnz           = data->values.size();
  id.irn           = data->rows.data();
  id.jcn           = data->columns.data();
  id.a             = data->values.data();
  id.size_schur    = schur.size();
  id.listvar_schur = data->schur.data();
  id.schur         = data->complement.data();
  id.schur_lld     = schur.size();
  // Centralised input, Schur complement centralised by rows on rank 0;
  // generous workspace: the Schur block is a dense front.
  icntl(id, 5)  = 0;
  icntl(id, 18) = 0;
  icntl(id, 19) = 1;
  icntl(id, 14) = 60;
  run(4);
  data->factorized = true;
  if (id.sym != 0)
    {
      // Only the lower triangle (by rows) is returned for symmetric matrices.
      const unsigned int n_s = schur.size();
      for (unsigned int i = 0; i < n_s; ++i)
        for (unsigned int j = i + 1; j < n_s; ++j)
          data->complement[i * n_s + j] = data->complement[j * n_s + i];
    }
  return data->complement;
}

void
MumpsSchur::solve_interior(std::vector<double> &rhs)
{
  if (rank == 0)
    try
      {
        DMUMPS_STRUC_C &id = data->id;
        AssertThrow(data->factorized,
                    dealii::ExcMessage("internal: MUMPS solve before factorisation"));
        id.rhs        = rhs.data();
        id.nrhs       = 1;
        id.lrhs       = id.n;
        icntl(id, 26) = 0;
        run(3);
      }
    catch (const dealii::ExceptionBase &)
      {
        // data->failure says why; every rank throws it below.
      }
  share_failure();
}
} // namespace ljcz
