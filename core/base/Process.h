#pragma once
/// \file Process.h
/// Child processes started with posix_spawn, never fork: the parent may be multi-threaded
/// (the workbench, a study's evaluation threads), and between fork and exec only
/// async-signal-safe calls are allowed. Pipes are close-on-exec, so no child inherits another
/// child's pipe ends.

#include <string>
#include <sys/types.h>
#include <vector>

namespace mpct {

struct SpawnOptions {
    bool pipeStdin = false;  ///< the child reads from a pipe we write to (Child::in)
    bool pipeStdout = false; ///< the child writes to a pipe we read from (Child::out)
    /// Non-empty: the child's stdout and stderr go to this file (created or truncated).
    std::string outputFile;
    bool searchPath = false; ///< look argv[0] up in PATH
};

struct Child {
    pid_t pid = -1;
    int in = -1;  ///< our end of the child's stdin, or -1
    int out = -1; ///< our end of the child's stdout, or -1
};

/// Starts `argv`. Returns a child with pid -1 and `error` set to why if it could not be started
/// (the program is missing or not executable, no pipes left).
Child spawn(const std::vector<std::string>& argv, const SpawnOptions& options, std::string& error);

/// Waits for `pid` and returns its exit status as waitpid gives it, or -1.
int waitFor(pid_t pid);

} // namespace mpct
