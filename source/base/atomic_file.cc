#include <ljcz/base/atomic_file.h>

#include <deal.II/base/exceptions.h>

#include <cstdio>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

namespace ljcz
{
namespace
{
/// fsync the file or directory at `path`; false when it cannot be opened or synced.
bool
sync_to_disk(const std::string &path)
{
  const int descriptor = ::open(path.c_str(), O_RDONLY);
  if (descriptor < 0)
    return false;
  const bool synced = ::fsync(descriptor) == 0;
  return ::close(descriptor) == 0 && synced;
}
} // namespace

AtomicFile::AtomicFile(const std::string &path, const bool binary, const bool synced)
    : path(path), temporary(path + ".tmp"),
      file(temporary, binary ? std::ios::out | std::ios::binary : std::ios::out), synced(synced)
{
  AssertThrow(file, dealii::ExcMessage("cannot write the file " + path));
}

AtomicFile::~AtomicFile()
{
  if (!committed)
    {
      file.close();
      std::remove(temporary.c_str());
    }
}

void
AtomicFile::commit()
{
  file.close();
  AssertThrow(!file.fail() && (!synced || sync_to_disk(temporary)) &&
                  std::rename(temporary.c_str(), path.c_str()) == 0,
              dealii::ExcMessage("cannot write the file " + path));
  committed = true;
  if (synced)
    {
      const std::string directory = std::filesystem::path(path).parent_path().string();
      AssertThrow(sync_to_disk(directory.empty() ? "." : directory),
                  dealii::ExcMessage("cannot write the file " + path));
    }
}
} // namespace ljcz
