#pragma once

#include <string>

namespace nbv
{
/// A run's claim on its outputs: an exclusive lock (flock(2)) on a lock file, held while the object lives and
/// released when it goes, also when the process dies. A second run that would write the same files is refused
/// at its start instead of interleaving its bytes with the first's.
class OutputLock
{
public:
    /// Takes the lock on `lock_path` (created if needed). Throws std::runtime_error naming `outputs` (what the lock
    /// guards, for the message) when another process holds it, or naming the lock file when it cannot be made.
    OutputLock(const std::string &lock_path, const std::string &outputs);
    ~OutputLock();
    OutputLock(const OutputLock &) = delete;
    OutputLock &operator=(const OutputLock &) = delete;

private:
    int fd_{-1};
};

}  // namespace nbv
