#include "nbv/common/AtomicFile.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace nbv
{
namespace
{
[[noreturn]] void fail(const std::string &path, const std::string &what, int error)
{
    throw std::runtime_error("cannot write '" + path + "': " + what + ": " + std::strerror(error));
}

/// Writes all of `content` to `fd`, through short writes and interrupted ones; returns 0 or the errno.
int writeAll(int fd, const std::string &content)
{
    std::size_t done = 0;
    while (done < content.size())
    {
        const ssize_t wrote = ::write(fd, content.data() + done, content.size() - done);
        if (wrote < 0 && errno == EINTR)
            continue;
        if (wrote <= 0)
            return wrote < 0 ? errno : EIO;
        done += static_cast<std::size_t>(wrote);
    }
    return 0;
}

/// A device or pipe takes the bytes where it is: it cannot be replaced (and, as root, must not be).
void writeInPlace(const std::string &path, const std::string &content)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0)
        fail(path, "cannot open it", errno);
    const int error = writeAll(fd, content);
    if (::close(fd) != 0 && error == 0)
        fail(path, "the close failed", errno);
    if (error != 0)
        fail(path, "the write failed", error);
}

/// The file a symbolic link leads to, or `path` itself.
std::string followLink(const std::string &path)
{
    struct stat link_status;
    if (::lstat(path.c_str(), &link_status) != 0 || !S_ISLNK(link_status.st_mode))
        return path;
    char target[PATH_MAX];
    return ::realpath(path.c_str(), target) != nullptr ? std::string(target) : path;
}

}  // namespace

void writeFileAtomically(const std::string &path, const std::string &content)
{
    const std::string target = followLink(path);
    struct stat status;
    if (::stat(target.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
    {
        if (S_ISDIR(status.st_mode))
            fail(path, "it is a folder", EISDIR);
        writeInPlace(target, content);
        return;
    }
    const std::string temporary = target + ".part" + std::to_string(::getpid());
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        fail(path, "cannot create '" + temporary + "'", errno);
    int error = writeAll(fd, content);
    const char *step = "the write failed";
    if (error == 0 && ::fsync(fd) != 0)
    {
        error = errno;
        step = "the flush to the disk failed";
    }
    if (::close(fd) != 0 && error == 0)
    {
        error = errno;
        step = "the close failed";
    }
    if (error == 0 && ::rename(temporary.c_str(), target.c_str()) != 0)
    {
        error = errno;
        step = "cannot replace it";
    }
    if (error != 0)
    {
        ::unlink(temporary.c_str());
        fail(path, step, error);
    }
}

}  // namespace nbv
