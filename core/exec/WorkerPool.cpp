#include "exec/WorkerPool.h"

#include "base/Process.h"
#include "ocp/OcpModel.h"
#include "problem/ProblemReader.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <poll.h>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace mpct {

namespace {

void writeAll(int fd, const std::string& s)
{
    size_t off = 0;
    while (off < s.size()) {
        const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throw std::runtime_error(std::string("worker pipe: ") + std::strerror(errno));
        }
        off += static_cast<size_t>(n);
    }
}

} // namespace

WorkerPool::WorkerPool(const std::string& workerExe, int jobs, const WorkerSetup& setup)
{
    // A worker that dies must not kill us with SIGPIPE; the write error is reported instead.
    std::signal(SIGPIPE, SIG_IGN);
    const std::string setupLine = protocol::encodeSetup(setup) + "\n";
    SpawnOptions pipes;
    pipes.pipeStdin = true;
    pipes.pipeStdout = true;
    try {
        for (int i = 0; i < jobs; ++i) {
            std::string why;
            const Child c = spawn({workerExe, "worker"}, pipes, why);
            if (c.pid < 0)
                throw std::runtime_error("cannot start the worker " + workerExe + ": " + why);
            m_workers.push_back(Worker{c.pid, c.in, c.out, {}, -1});
            try {
                writeAll(c.in, setupLine);
            } catch (const std::runtime_error&) {
                throw std::runtime_error("worker process " + std::to_string(c.pid) + " (" + workerExe +
                                         ") ended before it took its set-up");
            }
        }
    } catch (...) {
        stopAll(); // the workers started so far end with us
        throw;
    }
}

WorkerPool::~WorkerPool() { stopAll(); }

void WorkerPool::stopAll()
{
    for (Worker& w : m_workers) {
        if (w.toChild >= 0)
            ::close(w.toChild);
        w.toChild = -1;
    }
    for (Worker& w : m_workers) {
        if (w.busyWith >= 0)
            ::kill(w.pid, SIGTERM); // mid-evaluation after a cancel: no need to wait for it
        waitFor(w.pid);
        if (w.fromChild >= 0)
            ::close(w.fromChild);
        w.fromChild = -1;
    }
    m_workers.clear();
}

void WorkerPool::run(const std::vector<EvalRequest>& requests,
                     const std::function<void(size_t, const BatchEvaluation&)>& done,
                     const std::function<bool()>& cancelled)
{
    size_t next = 0, finished = 0;
    auto dispatch = [&](Worker& w) {
        if (next >= requests.size() || (cancelled && cancelled()))
            return;
        w.busyWith = static_cast<long>(next);
        writeAll(w.toChild, protocol::encodeRequest(static_cast<long>(next), requests[next]) + "\n");
        ++next;
    };
    for (Worker& w : m_workers)
        dispatch(w);
    while (finished < next) {
        std::vector<pollfd> fds;
        for (const Worker& w : m_workers)
            fds.push_back(pollfd{w.fromChild, POLLIN, 0});
        // Wake up regularly so that a cancel is noticed while workers compute.
        const int rc = ::poll(fds.data(), fds.size(), 200);
        if (rc < 0 && errno != EINTR)
            throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
        for (size_t i = 0; i < fds.size(); ++i) {
            if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
                continue;
            Worker& w = m_workers[i];
            char buf[65536];
            const ssize_t n = ::read(w.fromChild, buf, sizeof buf);
            if (n <= 0) {
                if (n < 0 && errno == EINTR)
                    continue;
                throw std::runtime_error(
                    "worker process " + std::to_string(w.pid) + " ended unexpectedly" +
                    (w.busyWith >= 0 ? " while evaluating request " + std::to_string(w.busyWith) : ""));
            }
            w.buffer.append(buf, static_cast<size_t>(n));
            size_t nl;
            while ((nl = w.buffer.find('\n')) != std::string::npos) {
                const std::string line = w.buffer.substr(0, nl);
                w.buffer.erase(0, nl + 1);
                long id = -1;
                BatchEvaluation e;
                try {
                    e = protocol::decodeResult(line, id);
                } catch (const codec::DecodeError& bad) {
                    throw std::runtime_error("worker process " + std::to_string(w.pid) +
                                             " answered something that is not a result (" + bad.what() + ")");
                }
                if (id != w.busyWith)
                    throw std::runtime_error("worker answered request " + std::to_string(id) + ", expected " +
                                             std::to_string(w.busyWith));
                w.busyWith = -1;
                ++finished;
                done(static_cast<size_t>(id), e);
                dispatch(w);
            }
        }
        // Cancelled: stop waiting now; the evaluations still running are dropped (their workers
        // are terminated when the pool ends) and will be redone by a resumed study.
        if (cancelled && cancelled())
            break;
    }
}

std::unique_ptr<RemoteEvaluator> RemoteEvaluator::fromSetup(const std::string& setupLine, std::string& error)
{
    try {
        WorkerSetup s = protocol::decodeSetup(setupLine);
        ReadResult r = readProblem(s.problemText, s.problemFile);
        if (!r.problem) {
            error = r.errors.at(0).str();
            return nullptr;
        }
        return std::make_unique<RemoteEvaluator>(std::make_unique<ClosedLoopEvaluator>(
            OcpModel::compile(*r.problem, s.problemFile, s.backend), s.batches, s.options));
    } catch (const std::exception& e) {
        error = std::string("bad set-up: ") + e.what();
        return nullptr;
    }
}

std::string RemoteEvaluator::answer(const std::string& requestLine)
{
    long id = -1;
    try {
        EvalRequest req = protocol::decodeRequest(requestLine, id);
        return protocol::encodeResult(id, m_eval->evaluate(req));
    } catch (const std::exception& e) {
        return protocol::encodeError(id, e.what());
    }
}

int runWorker(std::FILE* in, std::FILE* out)
{
    // Ctrl-C in a terminal reaches the whole process group: the parent decides when to stop.
    std::signal(SIGINT, SIG_IGN);
    auto readLine = [&](std::string& line) {
        line.clear();
        int c;
        while ((c = std::fgetc(in)) != EOF) {
            if (c == '\n')
                return true;
            line.push_back(static_cast<char>(c));
        }
        return !line.empty();
    };
    std::string line;
    if (!readLine(line)) {
        std::fprintf(stderr, "mpctuner worker: no set-up received\n");
        return 2;
    }
    std::string why;
    std::unique_ptr<RemoteEvaluator> eval = RemoteEvaluator::fromSetup(line, why);
    if (!eval) {
        std::fprintf(stderr, "mpctuner worker: %s\n", why.c_str());
        return 2;
    }
    while (readLine(line)) {
        const std::string reply = eval->answer(line);
        std::fputs(reply.c_str(), out);
        std::fputc('\n', out);
        std::fflush(out);
    }
    return 0;
}

} // namespace mpct
