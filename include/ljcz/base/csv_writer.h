#ifndef ljcz_base_csv_writer_h
#define ljcz_base_csv_writer_h

#include <fstream>
#include <string>
#include <vector>

namespace ljcz
{
/**
 * Comma-separated table with one header line. Every row is flushed as it is
 * written, so a run that stops early leaves the converged rows intact.
 */
class CsvWriter
{
public:
  CsvWriter(const std::string &filename, const std::vector<std::string> &columns);

  /// Write one row; throws if a value is NaN or Inf (never written to an output).
  void
  write_row(const std::vector<double> &values);

private:
  std::string              filename;
  std::vector<std::string> columns;
  std::ofstream            file;
};
} // namespace ljcz

#endif
