#pragma once
/// \file NativeLibrary.h
/// C source compiled to a shared library with the system's C compiler and loaded into the
/// process, as acados and CasADi do with the code they generate. Compiled libraries are kept
/// in a cache directory under a hash of the source, the compiler and the machine, so a model
/// is compiled once per machine; concurrent processes compiling the same source each write
/// their own temporary file and rename it into place.
///
/// Environment: MPCT_CC (compiler, default "cc"), MPCT_CACHE_DIR (default
/// $XDG_CACHE_HOME/mpctuner or ~/.cache/mpctuner; a cache that cannot be written to is replaced
/// by $TMPDIR/mpctuner-<uid> for new libraries).

#include <memory>
#include <string>

namespace mpct {

class NativeLibrary {
public:
    /// Compiles (or finds in the cache) and loads `source`. Returns null and sets `error` (the
    /// compiler's message, or why it could not run) on failure.
    static std::shared_ptr<const NativeLibrary> compile(const std::string& source, std::string& error);

    /// Where the library for `source` is kept (for the current compiler and machine).
    static std::string cachePath(const std::string& source);

    ~NativeLibrary();
    NativeLibrary(const NativeLibrary&) = delete;
    NativeLibrary& operator=(const NativeLibrary&) = delete;

    /// The address of an exported symbol, or null.
    void* symbol(const char* name) const;
    /// The shared object's path in the cache.
    const std::string& path() const { return m_path; }

private:
    NativeLibrary(void* handle, std::string path) : m_handle(handle), m_path(std::move(path)) {}
    void* m_handle;
    std::string m_path;
};

} // namespace mpct
