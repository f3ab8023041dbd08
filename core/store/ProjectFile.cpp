#include "store/ProjectFile.h"

#include "store/Schema.h"
#include "store/Sqlite.h"

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace mpct::projectfile {

namespace {

long bigEndian(const unsigned char* p, int bytes)
{
    unsigned long v = 0;
    for (int i = 0; i < bytes; ++i)
        v = (v << 8) | p[i];
    return static_cast<long>(v);
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) { throw StoreError(path + ": " + why); }

} // namespace

Header readHeader(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK); // a FIFO must not block
    if (fd < 0)
        refuse(path,
               errno == ENOENT ? "no such project file" : "cannot be read (" + std::string(std::strerror(errno)) + ")");
    unsigned char h[100] = {};
    struct stat st {};
    const ssize_t n = ::fstat(fd, &st) == 0 ? ::read(fd, h, sizeof h) : -1;
    ::close(fd);
    if (n == 0)
        refuse(path, "is empty: not an MPC Tuner project");
    if (n < 16 || std::memcmp(h, "SQLite format 3", 16) != 0)
        refuse(path, "is not an MPC Tuner project (not an SQLite database)");
    if (n < 100)
        refuse(path, "is corrupted (truncated inside its header)");
    Header r;
    r.fileSize = st.st_size;
    const long ps = bigEndian(h + 16, 2);
    r.pageSize = ps == 1 ? 65536 : static_cast<int>(ps);
    if (r.pageSize < 512 || (r.pageSize & (r.pageSize - 1)) != 0)
        refuse(path, "is corrupted (page size " + std::to_string(ps) + " in its header)");
    r.wal = h[18] == 2 && h[19] == 2;
    r.pageCount = bigEndian(h + 28, 4);
    r.pageCountValid = r.pageCount > 0 && bigEndian(h + 24, 4) == bigEndian(h + 92, 4);
    r.userVersion = bigEndian(h + 60, 4);
    r.applicationId = bigEndian(h + 68, 4);
    if (r.fileSize % r.pageSize != 0)
        refuse(path, "is corrupted (truncated: " + std::to_string(r.fileSize) + " bytes is not a whole number of " +
                         std::to_string(r.pageSize) + "-byte pages)");
    // With a journal beside it the file may lag behind its pages in the log; without, its size
    // is what its header says.
    if (r.pageCountValid && !hasJournal(path) && r.fileSize != static_cast<long long>(r.pageCount) * r.pageSize)
        refuse(path, "is corrupted (truncated: " + std::to_string(r.fileSize / r.pageSize) + " of its " +
                         std::to_string(r.pageCount) + " pages are there)");
    return r;
}

std::string directoryOf(const std::string& path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : (slash == 0 ? std::string("/") : path.substr(0, slash));
}

bool hasJournal(const std::string& path)
{
    struct stat st {};
    return ::stat((path + "-wal").c_str(), &st) == 0;
}

sqlite3* openForReading(const std::string& path)
{
    const bool immutable = !hasJournal(path) || ::access(directoryOf(path).c_str(), W_OK) != 0;
    sqlite3* db = nullptr;
    int rc;
    if (immutable) {
        // Percent-encode what a URI path cannot hold as is.
        std::string uri = "file:";
        for (unsigned char c : path) {
            if (c == '%' || c == '?' || c == '#') {
                char b[4];
                std::snprintf(b, sizeof b, "%%%02X", c);
                uri += b;
            } else {
                uri += static_cast<char>(c);
            }
        }
        rc = sqlite3_open_v2((uri + "?immutable=1").c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
    } else {
        rc = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    }
    if (rc != SQLITE_OK) {
        const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        refuse(path, "cannot open: " + msg);
    }
    sqlite3_busy_timeout(db, 2000);
    return db;
}

void removeDebris(const std::string& path)
{
    const std::string dir = directoryOf(path);
    const auto slash = path.find_last_of('/');
    const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".creating-";
    DIR* d = ::opendir(dir.c_str());
    if (!d)
        return;
    std::vector<std::string> dead;
    while (const dirent* e = ::readdir(d)) {
        const std::string name = e->d_name;
        if (name.rfind(prefix, 0) != 0)
            continue;
        // PID, then nothing or a journal's suffix
        size_t end = prefix.size();
        while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end])))
            ++end;
        const std::string rest = name.substr(end);
        if (end == prefix.size() || !(rest.empty() || rest == "-journal" || rest == "-wal" || rest == "-shm"))
            continue;
        const long pid = std::strtol(name.substr(prefix.size(), end - prefix.size()).c_str(), nullptr, 10);
        if (pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
            dead.push_back(dir + "/" + name);
    }
    ::closedir(d);
    for (const std::string& f : dead)
        ::unlink(f.c_str());
}

namespace {

/// The empty project's bytes: the schema built in memory and serialised (no file, no journal).
std::string emptyImage(const std::string& path)
{
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(":memory:", &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_MEMORY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        refuse(path, "cannot create the project: out of memory");
    }
    try {
        schema::create(db, path);
    } catch (...) {
        sqlite3_close(db);
        throw;
    }
    sqlite3_int64 size = 0;
    unsigned char* bytes = sqlite3_serialize(db, "main", &size, 0);
    std::string image = bytes ? std::string(reinterpret_cast<const char*>(bytes), static_cast<size_t>(size)) : "";
    sqlite3_free(bytes);
    sqlite3_close(db);
    if (image.size() < 100)
        refuse(path, "cannot create the project: the empty database could not be serialised");
    // In WAL mode from its first byte (the file format's write and read versions, offsets 18 and
    // 19, are 2): the store's switch to WAL then writes nothing, so the project's first writes
    // leave no rollback journal beside it for a kill to find.
    image[18] = image[19] = 2;
    return image;
}

bool writeAll(int fd, const std::string& bytes)
{
    for (size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += static_cast<size_t>(n);
    }
    return ::fsync(fd) == 0;
}

/// The image as an unnamed file of `path`'s directory, linked as `path`: 0 when done (or when
/// `path` appeared meanwhile), else the errno of what failed (the file system may have no unnamed
/// files: EOPNOTSUPP, EISDIR, EINVAL).
int linkUnnamed(const std::string& path, const std::string& image)
{
#ifdef O_TMPFILE
    const int fd = ::open(directoryOf(path).c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0644);
    if (fd < 0)
        return errno;
    int err = 0;
    if (!writeAll(fd, image))
        err = errno ? errno : EIO;
    else if (::linkat(AT_FDCWD, ("/proc/self/fd/" + std::to_string(fd)).c_str(), AT_FDCWD, path.c_str(),
                      AT_SYMLINK_FOLLOW) != 0 &&
             errno != EEXIST)
        err = errno;
    ::close(fd);
    return err;
#else
    (void)path;
    (void)image;
    return EOPNOTSUPP;
#endif
}

/// The complete file `tmp` linked as `path` (renamed where there are no hard links), then removed.
void linkIntoPlace(const std::string& tmp, const std::string& path)
{
    int rc = ::link(tmp.c_str(), path.c_str());
    int err = errno;
    if (rc != 0 && err != EEXIST && ::access(path.c_str(), F_OK) != 0) {
        // A file system without hard links: a rename, which is atomic too (but would replace a
        // project created in between, which the check just above makes unlikely).
        rc = ::rename(tmp.c_str(), path.c_str());
        err = errno;
    }
    ::unlink(tmp.c_str());
    for (const char* ext : {"-wal", "-shm"})
        ::unlink((tmp + ext).c_str());
    if (rc != 0 && err != EEXIST)
        refuse(path, "cannot create the project: " + std::string(std::strerror(err)));
}

} // namespace

void createEmpty(const std::string& path)
{
    // Journals beside a project that does not exist belong to one deleted without them: SQLite
    // would replay them into the new file and find it corrupted.
    if (::access(path.c_str(), F_OK) != 0)
        for (const char* ext : {"-wal", "-shm", "-journal"})
            ::unlink((path + ext).c_str());
    const std::string image = emptyImage(path);
    const int unnamed = linkUnnamed(path, image);
    if (unnamed == 0)
        return;
    if (unnamed != EOPNOTSUPP && unnamed != EISDIR && unnamed != EINVAL && unnamed != ENOENT)
        refuse(path, "cannot create the project: " + std::string(std::strerror(unnamed)));
    // No unnamed files here: the same bytes under a temporary name, linked into place.
    const std::string tmp = path + ".creating-" + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_CREAT | O_TRUNC | O_WRONLY | O_CLOEXEC, 0644);
    if (fd < 0 || !writeAll(fd, image)) {
        const int err = errno;
        if (fd >= 0)
            ::close(fd);
        ::unlink(tmp.c_str());
        refuse(path, "cannot create the project: " + std::string(std::strerror(err)));
    }
    ::close(fd);
    linkIntoPlace(tmp, path);
}

WriteLock::WriteLock(const std::string& path)
{
    m_fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (m_fd < 0 || ::flock(m_fd, LOCK_EX | LOCK_NB) != 0) {
        if (m_fd >= 0)
            ::close(m_fd);
        refuse(path, "is in use by another MPC Tuner process (close it, or wait until its study ends)");
    }
}

WriteLock::~WriteLock() { ::close(m_fd); }

bool inUse(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
    ::close(fd);
    return busy;
}

} // namespace mpct::projectfile
