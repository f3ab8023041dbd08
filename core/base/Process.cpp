#include "base/Process.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace mpct {

Child spawn(const std::vector<std::string>& argv, const SpawnOptions& o, std::string& error)
{
    Child c;
    int toChild[2] = {-1, -1}, fromChild[2] = {-1, -1};
    auto closeAll = [&] {
        for (int fd : {toChild[0], toChild[1], fromChild[0], fromChild[1]})
            if (fd >= 0)
                ::close(fd);
    };
    if ((o.pipeStdin && ::pipe2(toChild, O_CLOEXEC) != 0) || (o.pipeStdout && ::pipe2(fromChild, O_CLOEXEC) != 0)) {
        error = std::string("cannot create pipes: ") + std::strerror(errno);
        closeAll();
        return c;
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    if (o.pipeStdin)
        posix_spawn_file_actions_adddup2(&fa, toChild[0], 0); // dup2 clears close-on-exec on fd 0
    if (o.pipeStdout)
        posix_spawn_file_actions_adddup2(&fa, fromChild[1], 1);
    if (!o.outputFile.empty()) {
        posix_spawn_file_actions_addopen(&fa, 1, o.outputFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&fa, 1, 2);
    }
    std::vector<std::string> args = argv;
    std::vector<char*> cargv;
    for (auto& a : args)
        cargv.push_back(a.data());
    cargv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = o.searchPath ? posix_spawnp(&pid, cargv[0], &fa, nullptr, cargv.data(), environ)
                                : posix_spawn(&pid, cargv[0], &fa, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) {
        error = std::strerror(rc);
        closeAll();
        return c;
    }
    // The child's ends are its own now.
    if (o.pipeStdin)
        ::close(toChild[0]);
    if (o.pipeStdout)
        ::close(fromChild[1]);
    c.pid = pid;
    c.in = toChild[1];
    c.out = fromChild[0];
    return c;
}

int waitFor(pid_t pid)
{
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR)
            return -1;
    return status;
}

} // namespace mpct
