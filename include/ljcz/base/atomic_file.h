#ifndef ljcz_base_atomic_file_h
#define ljcz_base_atomic_file_h

#include <fstream>
#include <string>

namespace ljcz
{
/**
 * An output file written under a temporary name (`<path>.tmp`) and renamed to `path`
 * by commit(): a run killed while writing leaves the previous version or none, never a
 * truncated file. Without commit() (an exception on the way) the temporary is removed.
 * Renaming over the old file also replaces it without truncating it, which ext4 writes
 * through to disk at close (4 ms a file against 0.1 ms, measured on the field series).
 * A `synced` file (a checkpoint) is also flushed to disk (fsync) before the rename and
 * its directory after it: a power cut then leaves the old file or the whole new one,
 * never a renamed file whose data had not reached the disk (about 1 ms a checkpoint
 * of the Mode-I block on ext4: 0.11 s for 107 checkpoints against 0.017 s without).
 */
class AtomicFile
{
public:
  explicit AtomicFile(const std::string &path, bool binary = false, bool synced = false);

  ~AtomicFile();

  AtomicFile(const AtomicFile &) = delete;
  AtomicFile &
  operator=(const AtomicFile &) = delete;

  std::ofstream &
  stream()
  {
    return file;
  }

  /// Close and rename; throws when either fails (a full disk).
  void
  commit();

private:
  std::string   path, temporary;
  std::ofstream file;
  bool          synced;
  bool          committed = false;
};
} // namespace ljcz

#endif
