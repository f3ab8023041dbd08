#pragma once
/// \file Files.h
/// Reading a file a user names: only a regular file (a FIFO would block every command, a link to
/// /dev/zero grow without end), and never more than its format can hold.

#include <stdexcept>
#include <string>

namespace mpct {

/// Why a file could not be read, with the path first ("x.toml: is not a regular file ...").
/// "PATH: reason"; a reader of a document places it at the file's first line and column.
struct FileError : std::runtime_error {
    FileError(const std::string& path, const std::string& why)
        : std::runtime_error(path + ": " + why), file(path), reason(why)
    {
    }
    std::string file, reason;
    /// "PATH:1:1: reason": the position every refusal of a document carries.
    std::string positioned() const { return file + ":1:1: " + reason; }
};

/// The whole file at `path`. Throws FileError when it does not exist or cannot be read, is not a
/// regular file (after symbolic links), or holds more than `maxBytes` (`what` names the content
/// in that message: "a problem document is at most 16 MiB").
std::string readRegularFile(const std::string& path, size_t maxBytes, const std::string& what);

/// Why `path` is not a regular file ("is a directory", "is a FIFO", ...), "" when it is one or
/// does not exist.
std::string notRegularFile(const std::string& path);

} // namespace mpct
