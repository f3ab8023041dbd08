#include "base/Machine.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace mpct {

namespace {
/// The first value of each of `keys` in /proc/cpuinfo ("" where absent).
std::pair<std::string, std::string> cpuinfo(const std::string& a, const std::string& b)
{
    std::ifstream in("/proc/cpuinfo");
    std::string line, va, vb;
    while (std::getline(in, line) && (va.empty() || vb.empty())) {
        if (va.empty() && line.rfind(a, 0) == 0)
            va = line;
        if (vb.empty() && line.rfind(b, 0) == 0)
            vb = line;
    }
    return {va, vb};
}
} // namespace

std::string machineDescription()
{
    char host[256] = "?";
    ::gethostname(host, sizeof host - 1);
    const std::string line = cpuinfo("model name", "model name").first;
    const auto colon = line.find(':');
    const std::string cpu = colon == std::string::npos || colon + 2 > line.size() ? "?" : line.substr(colon + 2);
    return std::string(host) + ", " + cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

std::string machineSignature()
{
    const auto [model, flags] = cpuinfo("model name", "flags");
    return model + "\n" + flags;
}

unsigned long long fnv1a64(const std::string& s, unsigned long long h)
{
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string cacheDirectory()
{
    if (const char* d = std::getenv("MPCT_CACHE_DIR"); d && *d)
        return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x)
        return std::string(x) + "/mpctuner";
    if (const char* h = std::getenv("HOME"); h && *h)
        return std::string(h) + "/.cache/mpctuner";
    const char* t = std::getenv("TMPDIR");
    return std::string(t && *t ? t : "/tmp") + "/mpctuner-" + std::to_string(getuid());
}

std::string utcTimestamp()
{
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return b;
}

bool makeDirectories(const std::string& path)
{
    for (size_t i = 1; i <= path.size(); ++i)
        if (i == path.size() || path[i] == '/') {
            const std::string part = path.substr(0, i);
            if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST)
                return false;
        }
    return true;
}

bool writeFileAtomically(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        f << text;
        if (!f.flush()) {
            std::remove(tmp.c_str());
            return false;
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        return false;
    }
    return true;
}

} // namespace mpct
