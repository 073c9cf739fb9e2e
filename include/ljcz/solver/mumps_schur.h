#ifndef ljcz_solver_mumps_schur_h
#define ljcz_solver_mumps_schur_h

#include <mpi.h>

#include <memory>
#include <vector>

namespace ljcz
{
/**
 * MUMPS's Schur complement (ICNTL(19)): one factorisation of a sparse matrix
 * whose last eliminated variables are a chosen set s gives the dense
 * S = A_ss - A_si A_ii^-1 A_is at about the cost of factorising A_ii, far
 * cheaper than one solve per Schur variable. Matrix and Schur complement are
 * centralised on rank 0, and MUMPS runs there alone: on several ranks its
 * asynchronous factorisation adds the contributions of the fronts in the order
 * they arrive, and two runs on 2 ranks gave Schur complements that differed in
 * their last bits (1 run in 6 on prm/mode_I.prm, 3e-11 of the elastic energy at
 * the end), where a run must repeat itself bit for bit (a restart continues it).
 * All calls are collective: a failure on rank 0 is thrown on every rank.
 */
class MumpsSchur
{
public:
  explicit MumpsSchur(MPI_Comm communicator);
  ~MumpsSchur();

  MumpsSchur(const MumpsSchur &) = delete;
  MumpsSchur &
  operator=(const MumpsSchur &) = delete;

  /**
   * Factorise the n x n matrix given on rank 0 as 0-based (row, column, value)
   * triplets (duplicates are summed) with the Schur variables `schur` (0-based).
   * Returns on rank 0 the Schur complement, row-major, size schur.size()^2.
   */
  std::vector<double>
  factorize(unsigned int               n,
            const std::vector<int>    &rows,
            const std::vector<int>    &columns,
            const std::vector<double> &values,
            const std::vector<int>    &schur);

  /// Solve A_ii x_i = b_i with the Schur variables held at zero; rhs of size n on rank 0, in place.
  void
  solve_interior(std::vector<double> &rhs);

private:
  struct Data;
  void
  run(int job);

  /// Start a MUMPS instance: symmetry 1 = positive definite, 0 = general.
  void
  initialize(int symmetry);

  std::vector<double>
  factorize_once(unsigned int               n,
                 const std::vector<int>    &rows,
                 const std::vector<int>    &columns,
                 const std::vector<double> &values,
                 const std::vector<int>    &schur);

  /// Throw on every rank what the last MUMPS call on rank 0 failed with, if it did.
  void
  share_failure();

  MPI_Comm     communicator;
  unsigned int rank;
  /// Rank 0 alone (MPI_COMM_NULL on the others): MUMPS's communicator.
  MPI_Comm              solver_communicator = MPI_COMM_NULL;
  std::unique_ptr<Data> data;
};
} // namespace ljcz

#endif
