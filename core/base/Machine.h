#pragma once
/// \file Machine.h
/// What this machine is, as the project records it.

#include <string>

namespace mpct {

/// "host, CPU model, N cores": recorded with every study.
std::string machineDescription();
/// The processor's model name and instruction-set flags (/proc/cpuinfo): what natively compiled
/// code depends on besides its source.
std::string machineSignature();
/// Where mpctuner keeps what it makes once per machine (native libraries, device profiles):
/// MPCT_CACHE_DIR, else $XDG_CACHE_HOME/mpctuner, ~/.cache/mpctuner, $TMPDIR/mpctuner-<uid>.
std::string cacheDirectory();
/// "2026-12-16T13:44:33Z".
std::string utcTimestamp();
/// mkdir -p; false if a part cannot be made.
bool makeDirectories(const std::string& path);
/// Writes `text` to `path` whole or not at all (a temporary file beside it, then renamed); false
/// if it cannot be written.
bool writeFileAtomically(const std::string& path, const std::string& text);
/// FNV-1a, 64 bits, continuing from `h`: a content hash for caches and labels, not a security
/// measure.
unsigned long long fnv1a64(const std::string& s, unsigned long long h = 14695981039346656037ull);

} // namespace mpct
