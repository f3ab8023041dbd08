#include "base/NativeLibrary.h"

#include "base/Machine.h"
#include "base/Process.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace mpct {

namespace {

std::string envOr(const char* name, const std::string& fallback)
{
    const char* v = std::getenv(name);
    return v && *v ? std::string(v) : fallback;
}

std::string readFile(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Compiles `source` into the shared object `so` (through a temporary file and a rename).
bool compileTo(const std::string& cc, const std::vector<std::string>& flags, const std::string& source,
               const std::string& dir, const std::string& so, std::string& error)
{
    if (!makeDirectories(dir)) {
        error = "cannot create the cache directory " + dir + ": " + std::strerror(errno);
        return false;
    }
    const std::string tmp =
        so + "." + std::to_string(getpid()) + "." + std::to_string(reinterpret_cast<std::uintptr_t>(&source));
    const std::string src = tmp + ".c", log = tmp + ".log", out = tmp + ".so";
    {
        std::ofstream f(src);
        f << source;
        if (!f.good()) {
            error = "cannot write " + src;
            return false;
        }
    }
    std::vector<std::string> args{cc};
    args.insert(args.end(), flags.begin(), flags.end());
    for (const std::string& a : {std::string("-o"), out, src, std::string("-lm")})
        args.push_back(a);
    SpawnOptions options;
    options.outputFile = log;
    options.searchPath = true;
    std::string why;
    const Child child = spawn(args, options, why);
    int status = 0;
    if (child.pid < 0) {
        error = "cannot run the C compiler '" + cc + "': " + why;
    } else if ((status = waitFor(child.pid)) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        error = "the C compiler '" + cc + "' failed on " + src + ":\n" + readFile(log);
    } else if (std::rename(out.c_str(), so.c_str()) != 0) {
        error = "cannot move the compiled library to " + so + ": " + std::strerror(errno);
    }
    std::remove(log.c_str());
    std::remove(out.c_str());
    if (!error.empty())
        return false; // the source stays in the cache directory, for a look
    std::remove(src.c_str());
    return true;
}

} // namespace

namespace {

// The compiled code must round exactly like the interpreter: no contraction into fused
// multiply-adds and no fast-math. GCC 12's straight-line (SLP) vectoriser still forms a fused
// multiply-add-subtract despite -ffp-contract=off, so it is off too; loops and the generated
// vector types are vectorised all the same.
const std::vector<std::string>& compilerFlags()
{
    static const std::vector<std::string> flags{"-std=gnu11",
                                                "-O3",
                                                "-march=native",
                                                "-ffp-contract=off",
                                                "-fno-tree-slp-vectorize",
                                                "-fno-math-errno",
                                                "-fno-trapping-math",
                                                "-fPIC",
                                                "-shared"};
    return flags;
}

} // namespace

namespace {

std::string libraryName(const std::string& source)
{
    std::string key = envOr("MPCT_CC", "cc") + "\n" + machineSignature() + "\n";
    for (const auto& f : compilerFlags())
        key += f + " ";
    char hash[32];
    std::snprintf(hash, sizeof hash, "%016llx", fnv1a64(source, fnv1a64(key)));
    return std::string("native-") + hash + ".so";
}

/// Where a new library can be written: the cache directory, or, if that cannot be created
/// or written (a read-only home), a directory of this user's in the temporary directory.
std::string writableDirectory()
{
    const std::string dir = cacheDirectory();
    if (makeDirectories(dir) && access(dir.c_str(), W_OK) == 0)
        return dir;
    const std::string fallback = envOr("TMPDIR", "/tmp") + "/mpctuner-" + std::to_string(getuid());
    makeDirectories(fallback);
    return fallback;
}

} // namespace

std::string NativeLibrary::cachePath(const std::string& source) { return cacheDirectory() + "/" + libraryName(source); }

std::shared_ptr<const NativeLibrary> NativeLibrary::compile(const std::string& source, std::string& error)
{
    const std::string cc = envOr("MPCT_CC", "cc");
    const std::vector<std::string>& flags = compilerFlags();
    struct stat st {};
    // A library already in the cache is used even if the cache cannot be written to.
    const std::string name = libraryName(source); // hashes the source and reads /proc/cpuinfo: once
    std::string so = cacheDirectory() + "/" + name;
    if (stat(so.c_str(), &st) != 0)
        so = writableDirectory() + "/" + name;
    const std::string dir = so.substr(0, so.rfind('/'));

    // A cached library that does not load (truncated by a full disk, from another system) is
    // compiled again, once.
    for (int attempt = 0; attempt < 2; ++attempt) {
        error.clear();
        if (stat(so.c_str(), &st) != 0 && !compileTo(cc, flags, source, dir, so, error))
            return nullptr;
        if (void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL))
            return std::shared_ptr<const NativeLibrary>(new NativeLibrary(h, so));
        error = std::string("cannot load ") + so + ": " + dlerror();
        std::remove(so.c_str());
    }
    return nullptr;
}

NativeLibrary::~NativeLibrary() { dlclose(m_handle); }

void* NativeLibrary::symbol(const char* name) const { return dlsym(m_handle, name); }

} // namespace mpct
