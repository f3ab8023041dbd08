#include "base/Files.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mpct {

namespace {
std::string kindOf(mode_t m)
{
    if (S_ISDIR(m))
        return "is a directory";
    if (S_ISFIFO(m))
        return "is a FIFO (a pipe), not a file";
    if (S_ISCHR(m) || S_ISBLK(m))
        return "is a device, not a file";
    if (S_ISSOCK(m))
        return "is a socket, not a file";
    return "is not a regular file";
}
} // namespace

std::string notRegularFile(const std::string& path)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode))
        return {};
    return kindOf(st.st_mode);
}

std::string readRegularFile(const std::string& path, size_t maxBytes, const std::string& what)
{
    // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer before fstat can
    // tell what it is.
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0)
        throw FileError(path, (errno == ENOENT ? std::string("no such file")
                                               : "cannot be read (" + std::string(std::strerror(errno)) + ")"));
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        const std::string why = ::fstat(fd, &st) != 0 ? std::string("cannot be read") : kindOf(st.st_mode);
        ::close(fd);
        throw FileError(path, why);
    }
    if (static_cast<unsigned long long>(st.st_size) > maxBytes) {
        ::close(fd);
        throw FileError(path, std::to_string(st.st_size) + " bytes; " + what);
    }
    std::string text;
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            throw FileError(path, std::string("cannot be read (") + std::strerror(e) + ")");
        }
        if (n == 0)
            break;
        text.append(buf, static_cast<size_t>(n));
        if (text.size() > maxBytes) { // it grew while being read
            ::close(fd);
            throw FileError(path, "more than " + std::to_string(maxBytes) + " bytes; " + what);
        }
    }
    ::close(fd);
    return text;
}

} // namespace mpct
