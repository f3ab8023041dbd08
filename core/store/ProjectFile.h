#pragma once
/// \file ProjectFile.h
/// The project file as a file: what its header says (read without SQLite, which would create
/// -wal and -shm files beside a file that is then refused), creating it atomically, opening it
/// for reading without creating anything, and the one-writer lock.

#include <sqlite3.h>

#include <string>

namespace mpct::projectfile {

/// The fields of the SQLite header the store checks (SQLite file format, section 1.3).
struct Header {
    int pageSize = 0;
    long pageCount = 0; ///< pages the header says the file has (if pageCountValid)
    bool pageCountValid = false;
    bool wal = false;       ///< the file is in WAL mode
    long userVersion = 0;   ///< the project's schema version
    long applicationId = 0; ///< "MPCT" for a project
    long long fileSize = 0;
};

/// Reads the header of `path` and checks that it is an SQLite database whose size agrees with
/// its header; throws StoreError naming the file.
Header readHeader(const std::string& path);

/// The directory `path` is in ("." for a bare name).
std::string directoryOf(const std::string& path);
/// True if a write-ahead log lies beside `path` (a writer is open, or one died).
bool hasJournal(const std::string& path);

/// A connection for reading that creates nothing beside the file: immutable when no journal
/// lies beside it (nobody is writing) or the directory cannot be written, a normal read-only
/// connection otherwise (the journal files exist already). Throws StoreError.
sqlite3* openForReading(const std::string& path);

/// Creates an empty, complete project at `path` that did not exist: built in memory, written to an
/// unnamed file of its directory (O_TMPFILE) and linked into place whole, so that a kill at any
/// instant leaves either no file at all or a complete project; where the file system has no
/// unnamed files, built under a temporary name (which removeDebris clears after a kill). Throws
/// StoreError; if `path` appeared meanwhile, leaves it alone.
void createEmpty(const std::string& path);
/// Removes what a process killed while creating `path` left beside it: its `path.creating-PID`
/// file and that file's journals, for each PID that is no longer running.
void removeDebris(const std::string& path);

/// One writer per project: a second process gets a clear message instead of interleaving its
/// study with ours. flock is released by the kernel if we die (kill -9 included).
class WriteLock {
public:
    explicit WriteLock(const std::string& path); ///< throws StoreError if another process holds it
    ~WriteLock();
    WriteLock(const WriteLock&) = delete;
    WriteLock& operator=(const WriteLock&) = delete;

private:
    int m_fd = -1;
};

/// True when another process holds the write lock of `path`.
bool inUse(const std::string& path);

} // namespace mpct::projectfile
