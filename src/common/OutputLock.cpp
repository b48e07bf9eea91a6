#include "nbv/common/OutputLock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace nbv
{
OutputLock::OutputLock(const std::string &lock_path, const std::string &outputs)
  : fd_(::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644))
{
    if (fd_ < 0)
        throw std::runtime_error("cannot lock " + outputs + ": cannot create '" + lock_path +
                                 "': " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) == 0)
        return;
    const int error = errno;
    ::close(fd_);
    if (error == EWOULDBLOCK)
        throw std::runtime_error("another run is writing " + outputs + " (it holds '" + lock_path +
                                 "'): give each run its own output folder");
    throw std::runtime_error("cannot lock " + outputs + ": '" + lock_path + "': " + std::strerror(error));
}

OutputLock::~OutputLock()
{
    ::close(fd_);  // releases the lock; the file stays, so that no run ever locks a file another has unlinked
}

}  // namespace nbv
