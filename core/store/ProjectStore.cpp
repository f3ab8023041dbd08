#include "store/ProjectStore.h"

#include "exec/Protocol.h"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <fstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>

namespace mpct {

using nlohmann::json;

namespace {

/// One prepared statement; finalised on scope exit.
class Stmt {
public:
    Stmt(sqlite3* db, const std::string& sql) : m_db(db)
    {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &m_s, nullptr) != SQLITE_OK)
            throw StoreError(std::string("project file: ") + sqlite3_errmsg(db) + " in: " + sql);
    }
    ~Stmt() { sqlite3_finalize(m_s); }
    Stmt& bind(int i, long v)
    {
        sqlite3_bind_int64(m_s, i, v);
        return *this;
    }
    Stmt& bind(int i, int v) { return bind(i, static_cast<long>(v)); }
    Stmt& bind(int i, double v)
    {
        sqlite3_bind_double(m_s, i, v);
        return *this;
    }
    Stmt& bind(int i, const std::string& v)
    {
        sqlite3_bind_text(m_s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
        return *this;
    }
    /// True while there is a row.
    bool step()
    {
        const int rc = sqlite3_step(m_s);
        if (rc == SQLITE_ROW)
            return true;
        if (rc == SQLITE_DONE)
            return false;
        throw StoreError(std::string("project file: ") + sqlite3_errmsg(m_db));
    }
    long integer(int c) const { return sqlite3_column_int64(m_s, c); }
    double real(int c) const { return sqlite3_column_double(m_s, c); }
    std::string text(int c) const
    {
        const unsigned char* t = sqlite3_column_text(m_s, c);
        return t ? std::string(reinterpret_cast<const char*>(t), static_cast<size_t>(sqlite3_column_bytes(m_s, c))) : std::string();
    }

private:
    sqlite3* m_db;
    sqlite3_stmt* m_s = nullptr;
};

/// BEGIN IMMEDIATE ... COMMIT, rolled back if an exception leaves the scope.
class Transaction {
public:
    explicit Transaction(sqlite3* db) : m_db(db) { run("BEGIN IMMEDIATE"); }
    ~Transaction()
    {
        if (!m_done)
            sqlite3_exec(m_db, "ROLLBACK", nullptr, nullptr, nullptr);
    }
    void commit()
    {
        run("COMMIT");
        m_done = true;
    }

private:
    void run(const char* sql)
    {
        char* err = nullptr;
        if (sqlite3_exec(m_db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
            std::string m = err ? err : "error";
            sqlite3_free(err);
            throw StoreError(std::string("project file: ") + m);
        }
    }
    sqlite3* m_db;
    bool m_done = false;
};

std::string nowIso()
{
    const std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return b;
}

std::string machineDescription()
{
    char host[256] = "?";
    ::gethostname(host, sizeof host - 1);
    std::string cpu = "?";
    std::ifstream f("/proc/cpuinfo");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("model name", 0) == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    return std::string(host) + ", " + cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores";
}

// Schema version 1: the first release. Version 2 added `trajectories`; `migrate` upgrades.
const char* kSchemaV1 = R"sql(
CREATE TABLE problems (
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, text TEXT NOT NULL, file TEXT NOT NULL,
  hash TEXT NOT NULL, created TEXT NOT NULL);
CREATE TABLE studies (
  id INTEGER PRIMARY KEY, problem_id INTEGER NOT NULL REFERENCES problems(id),
  options TEXT NOT NULL, status TEXT NOT NULL, machine TEXT NOT NULL,
  started TEXT NOT NULL, finished TEXT NOT NULL DEFAULT '', wall_seconds REAL NOT NULL DEFAULT 0);
CREATE TABLE scenarios (
  study_id INTEGER NOT NULL REFERENCES studies(id), batch INTEGER NOT NULL, idx INTEGER NOT NULL,
  x0 TEXT NOT NULL, p TEXT NOT NULL, q TEXT NOT NULL, PRIMARY KEY (study_id, batch, idx));
CREATE TABLE evaluations (
  study_id INTEGER NOT NULL REFERENCES studies(id), seq INTEGER NOT NULL,
  pi TEXT NOT NULL, batch INTEGER NOT NULL, mode TEXT NOT NULL, outcomes TEXT NOT NULL,
  seconds REAL NOT NULL, PRIMARY KEY (study_id, seq));
CREATE TABLE exclusions (
  study_id INTEGER NOT NULL REFERENCES studies(id), batch INTEGER NOT NULL,
  excluded INTEGER NOT NULL, PRIMARY KEY (study_id, batch));
CREATE TABLE candidates (
  study_id INTEGER NOT NULL REFERENCES studies(id), idx INTEGER NOT NULL, status TEXT NOT NULL,
  cost REAL NOT NULL, data TEXT NOT NULL, PRIMARY KEY (study_id, idx));
)sql";

const char* kSchemaV2 = R"sql(
CREATE TABLE trajectories (
  study_id INTEGER NOT NULL REFERENCES studies(id), candidate INTEGER NOT NULL,
  batch INTEGER NOT NULL, scenario INTEGER NOT NULL, data TEXT NOT NULL,
  PRIMARY KEY (study_id, candidate, batch, scenario));
)sql";

} // namespace

// ---- JSON helpers shared with exports ---------------------------------------------------------

std::string closedLoopToJson(const ClosedLoopResult& r)
{
    std::vector<int> status;
    for (auto s : r.status)
        status.push_back(static_cast<int>(s));
    return json{{"t", r.t},
                {"x", r.x},
                {"u", r.u},
                {"violation", r.violation},
                {"t_solver", r.tSolver},
                {"J_ol", r.Jol},
                {"iterations", r.iterations},
                {"status", status},
                {"m", r.m},
                {"budget", r.budget},
                {"real_time", r.realTime},
                {"constraints", r.constraints},
                {"contraction", r.contraction},
                {"c_rt", r.cRT},
                {"c_gamma", r.cGamma},
                {"c_cstr", r.cCstr},
                {"cost", r.cost},
                {"penalty", r.penalty},
                {"failed", r.failed},
                {"failure", r.failure},
                {"truncated", r.truncated},
                {"clock", r.clock}}
        .dump();
}

ClosedLoopResult closedLoopFromJson(const std::string& s)
{
    const json j = json::parse(s);
    ClosedLoopResult r;
    r.t = j.at("t").get<std::vector<double>>();
    r.x = j.at("x").get<std::vector<std::vector<double>>>();
    r.u = j.at("u").get<std::vector<std::vector<double>>>();
    r.violation = j.at("violation").get<std::vector<double>>();
    r.tSolver = j.at("t_solver").get<std::vector<double>>();
    r.Jol = j.at("J_ol").get<std::vector<double>>();
    r.iterations = j.at("iterations").get<std::vector<int>>();
    for (int v : j.at("status").get<std::vector<int>>())
        r.status.push_back(static_cast<SolveStatus>(v));
    r.m = j.at("m").get<int>();
    r.budget = j.at("budget").get<double>();
    r.realTime = j.at("real_time").get<bool>();
    r.constraints = j.at("constraints").get<bool>();
    r.contraction = j.at("contraction").get<bool>();
    r.cRT = j.at("c_rt").get<double>();
    r.cGamma = j.at("c_gamma").get<double>();
    r.cCstr = j.at("c_cstr").get<double>();
    r.cost = j.at("cost").get<double>();
    r.penalty = j.at("penalty").get<double>();
    r.failed = j.at("failed").get<bool>();
    r.failure = j.at("failure").get<std::string>();
    r.truncated = j.at("truncated").get<bool>();
    r.clock = j.at("clock").get<std::string>();
    return r;
}

std::string studyOptionsToJson(const StudyOptions& o)
{
    const DesignBounds& b = o.bounds;
    return json{{"trials", o.nTrials},
                {"batches", o.nBatches},
                {"batch_size", o.batchSize},
                {"eps", o.eps},
                {"seed", o.seed},
                {"scenario_seed", o.scenarioSeed},
                {"bounds",
                 {{"kappa", {b.kappaMin, b.kappaMax}},
                  {"mu_d", {b.muMin, b.muMax}},
                  {"N_pred", {b.nPredMin, b.nPredMax}},
                  {"n_ctr_min", b.nCtrMin},
                  {"rho_f", {b.rhoFMin, b.rhoFMax}},
                  {"rho_cstr", {b.rhoCstrMin, b.rhoCstrMax}},
                  {"max_iter", {b.maxIterMin, b.maxIterMax}},
                  {"sigma_max", b.sigmaMax},
                  {"log_penalties", b.logPenalties}}},
                {"evaluation", protocol::toJson(o.eval)},
                {"admitted_failures", o.admittedFailures},
                {"sample_solver", o.sampleSolver},
                {"alpha_search", toString(o.alphaSearch)},
                {"certification", toString(o.certification)},
                {"delta", o.delta}}
        .dump();
}

StudyOptions studyOptionsFromJson(const std::string& s)
{
    const json j = json::parse(s);
    StudyOptions o;
    o.nTrials = j.at("trials").get<int>();
    o.nBatches = j.at("batches").get<int>();
    o.batchSize = j.at("batch_size").get<int>();
    o.eps = j.at("eps").get<double>();
    o.seed = j.at("seed").get<std::uint64_t>();
    o.scenarioSeed = j.at("scenario_seed").get<std::uint64_t>();
    const json& b = j.at("bounds");
    o.bounds.kappaMin = b.at("kappa")[0];
    o.bounds.kappaMax = b.at("kappa")[1];
    o.bounds.muMin = b.at("mu_d")[0];
    o.bounds.muMax = b.at("mu_d")[1];
    o.bounds.nPredMin = b.at("N_pred")[0];
    o.bounds.nPredMax = b.at("N_pred")[1];
    o.bounds.nCtrMin = b.at("n_ctr_min");
    o.bounds.rhoFMin = b.at("rho_f")[0];
    o.bounds.rhoFMax = b.at("rho_f")[1];
    o.bounds.rhoCstrMin = b.at("rho_cstr")[0];
    o.bounds.rhoCstrMax = b.at("rho_cstr")[1];
    o.bounds.maxIterMin = b.at("max_iter")[0];
    o.bounds.maxIterMax = b.at("max_iter")[1];
    o.bounds.sigmaMax = b.at("sigma_max");
    o.bounds.logPenalties = b.at("log_penalties");
    o.eval = protocol::evalOptionsFromJson(j.at("evaluation"));
    o.admittedFailures = j.at("admitted_failures");
    o.sampleSolver = j.value("sample_solver", false);
    o.alphaSearch = alphaSearchFromString(j.value("alpha_search", std::string("realtime"))); // absent before it existed
    const std::string cert = j.at("certification");
    o.certification = cert == "paper" ? CertificationBound::Paper
                    : cert == "exact" ? CertificationBound::Exact
                                      : CertificationBound::Conservative;
    o.delta = j.at("delta");
    return o;
}

// ---- opening ----------------------------------------------------------------------------------

std::string ProjectStore::hashText(const std::string& text)
{
    std::uint64_t h = 0xCBF29CE484222325ull;
    for (unsigned char c : text)
        h = (h ^ c) * 0x100000001B3ull;
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}

ProjectStore::ProjectStore(sqlite3* db, std::string path, bool writable)
    : m_db(db), m_path(std::move(path)), m_writable(writable)
{
}

ProjectStore::~ProjectStore()
{
    if (m_db)
        sqlite3_close(m_db);
    if (m_lockFd >= 0)
        ::close(m_lockFd);
}

std::unique_ptr<ProjectStore> ProjectStore::open(const std::string& path, Mode mode)
{
    auto fail = [&](const std::string& why) { throw StoreError(path + ": " + why); };
    struct stat st{};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (!exists && mode != Mode::Create)
        fail("no such project file");
    if (exists && S_ISDIR(st.st_mode))
        fail("is a directory, not a project file");

    const std::string dir = [&] {
        const auto slash = path.find_last_of('/');
        return slash == std::string::npos ? std::string(".") : (slash == 0 ? std::string("/") : path.substr(0, slash));
    }();
    const bool writable = mode != Mode::ReadOnly;

    if (exists) {
        // Look at the header ourselves first: SQLite would happily treat some non-database
        // files as empty databases.
        std::ifstream f(path, std::ios::binary);
        if (!f)
            fail("cannot be read (permission denied?)");
        char head[16] = {};
        f.read(head, sizeof head);
        if (f.gcount() == 0)
            fail("is empty: not an MPC Tuner project");
        if (f.gcount() < 16 || std::memcmp(head, "SQLite format 3", 16) != 0)
            fail("is not an MPC Tuner project (not an SQLite database)");
        if (writable && ::access(path.c_str(), W_OK) != 0)
            fail("is read-only: open it read-only (list, export) or copy it to a writable place");
        if (writable && ::access(dir.c_str(), W_OK) != 0)
            fail("its directory " + dir + " is read-only (the journal cannot be written)");
    } else if (::access(dir.c_str(), W_OK) != 0) {
        fail("cannot create the project: directory " + dir + " is not writable");
    }

    sqlite3* db = nullptr;
    int rc;
    if (!writable && ::access(dir.c_str(), W_OK) != 0) {
        // A WAL database in a read-only directory: its -shm cannot be created, so SQLite is told
        // the file is immutable (nobody can write there anyway).
        const std::string uri = "file:" + path + "?immutable=1";
        rc = sqlite3_open_v2(uri.c_str(), &db, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
    } else {
        int flags = writable ? SQLITE_OPEN_READWRITE : SQLITE_OPEN_READONLY;
        if (!exists)
            flags |= SQLITE_OPEN_CREATE;
        rc = sqlite3_open_v2(path.c_str(), &db, flags, nullptr);
    }
    if (rc != SQLITE_OK) {
        const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        fail("cannot open: " + msg);
    }
    std::unique_ptr<ProjectStore> s(new ProjectStore(db, path, writable));
    sqlite3_busy_timeout(db, 2000);

    if (!exists) {
        s->lockForWriting();
        s->exec("PRAGMA application_id = " + std::to_string(kApplicationId));
        s->exec("PRAGMA journal_mode = WAL");
        s->exec("PRAGMA foreign_keys = ON");
        s->createSchema();
        return s;
    }

    // Read-only checks before anything could write to the file.
    long appId = 0, version = 0;
    try {
        Stmt a(db, "PRAGMA application_id");
        if (a.step())
            appId = a.integer(0);
        Stmt v(db, "PRAGMA user_version");
        if (v.step())
            version = v.integer(0);
    } catch (const StoreError&) {
        fail("is corrupted or not a database (its header cannot be read)");
    }
    if (appId != kApplicationId)
        fail("is an SQLite database but not an MPC Tuner project (application_id " + std::to_string(appId) + ")");
    if (version > kSchemaVersion)
        fail("was written by a newer MPC Tuner (schema " + std::to_string(version) + ", this version reads up to " +
             std::to_string(kSchemaVersion) + ")");
    if (version < 1)
        fail("has no schema version: not a complete MPC Tuner project");
    try {
        Stmt q(db, "PRAGMA quick_check");
        std::string verdict = q.step() ? q.text(0) : "no answer";
        if (verdict != "ok")
            fail("is corrupted (" + verdict + ")");
    } catch (const StoreError& e) {
        const std::string what = e.what();
        if (what.rfind(path + ":", 0) == 0)
            throw;
        fail("is corrupted (" + what + ")");
    }
    if (writable) {
        s->lockForWriting();
        s->exec("PRAGMA journal_mode = WAL");
        s->exec("PRAGMA foreign_keys = ON");
        s->exec("PRAGMA synchronous = NORMAL");
        if (version < kSchemaVersion)
            s->migrate(static_cast<int>(version));
    }
    return s;
}

bool ProjectStore::inUse(const std::string& path)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return false;
    const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
    ::close(fd);
    return busy;
}

void ProjectStore::lockForWriting()
{
    // One writer per project: a second process gets a clear message instead of interleaving
    // its study with ours. flock is released by the kernel if we die (kill -9 included).
    m_lockFd = ::open(m_path.c_str(), O_RDONLY | O_CLOEXEC);
    if (m_lockFd < 0 || ::flock(m_lockFd, LOCK_EX | LOCK_NB) != 0)
        throw StoreError(m_path + ": is in use by another MPC Tuner process (close it, or wait until its study ends)");
}

void ProjectStore::exec(const std::string& sql) const
{
    char* err = nullptr;
    if (sqlite3_exec(m_db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        std::string m = err ? err : "error";
        sqlite3_free(err);
        throw StoreError(m_path + ": " + m);
    }
}

void ProjectStore::createSchema()
{
    Transaction t(m_db);
    exec(kSchemaV1);
    exec(kSchemaV2);
    exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
    t.commit();
}

void ProjectStore::migrate(int from)
{
    Transaction t(m_db); // all or nothing
    if (from < 2)
        exec(kSchemaV2);
    exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
    t.commit();
}

int ProjectStore::schemaVersion() const
{
    Stmt v(m_db, "PRAGMA user_version");
    return v.step() ? static_cast<int>(v.integer(0)) : 0;
}

// ---- problems and studies ---------------------------------------------------------------------

long ProjectStore::addProblem(const std::string& text, const std::string& file, const std::string& name)
{
    const std::string hash = hashText(text);
    {
        Stmt q(m_db, "SELECT id FROM problems WHERE hash = ? AND text = ?");
        q.bind(1, hash).bind(2, text);
        if (q.step())
            return q.integer(0);
    }
    Stmt ins(m_db, "INSERT INTO problems (name, text, file, hash, created) VALUES (?, ?, ?, ?, ?)");
    ins.bind(1, name).bind(2, text).bind(3, file).bind(4, hash).bind(5, nowIso());
    ins.step();
    return sqlite3_last_insert_rowid(m_db);
}

StoredProblem ProjectStore::problem(long id) const
{
    Stmt q(m_db, "SELECT id, name, text, file, hash FROM problems WHERE id = ?");
    q.bind(1, id);
    if (!q.step())
        throw StoreError(m_path + ": no problem " + std::to_string(id));
    return StoredProblem{q.integer(0), q.text(1), q.text(2), q.text(3), q.text(4)};
}

std::vector<StoredProblem> ProjectStore::problems() const
{
    std::vector<StoredProblem> out;
    Stmt q(m_db, "SELECT id, name, text, file, hash FROM problems ORDER BY id");
    while (q.step())
        out.push_back(StoredProblem{q.integer(0), q.text(1), q.text(2), q.text(3), q.text(4)});
    return out;
}

long ProjectStore::addStudy(long problemId, const StudyOptions& options, const std::vector<std::vector<Scenario>>& batches)
{
    Transaction t(m_db);
    Stmt ins(m_db, "INSERT INTO studies (problem_id, options, status, machine, started) VALUES (?, ?, 'running', ?, ?)");
    ins.bind(1, problemId).bind(2, studyOptionsToJson(options)).bind(3, machineDescription()).bind(4, nowIso());
    ins.step();
    const long id = sqlite3_last_insert_rowid(m_db);
    for (size_t b = 0; b < batches.size(); ++b)
        for (size_t i = 0; i < batches[b].size(); ++i) {
            const Scenario& s = batches[b][i];
            Stmt one(m_db, "INSERT INTO scenarios (study_id, batch, idx, x0, p, q) VALUES (?, ?, ?, ?, ?, ?)");
            one.bind(1, id).bind(2, static_cast<int>(b)).bind(3, static_cast<int>(i));
            one.bind(4, json(s.x0).dump()).bind(5, json(s.p).dump()).bind(6, json(s.q).dump());
            one.step();
        }
    t.commit();
    return id;
}

namespace {
StoredStudy readStudy(Stmt& q)
{
    StoredStudy s;
    s.id = q.integer(0);
    s.problemId = q.integer(1);
    s.options = studyOptionsFromJson(q.text(2));
    s.status = q.text(3);
    s.machine = q.text(4);
    s.started = q.text(5);
    s.finished = q.text(6);
    s.wallSeconds = q.real(7);
    s.evaluations = static_cast<int>(q.integer(8));
    return s;
}
const char* kStudyColumns =
    "SELECT id, problem_id, options, status, machine, started, finished, wall_seconds, "
    "(SELECT COUNT(*) FROM evaluations e WHERE e.study_id = studies.id) FROM studies ";
} // namespace

StoredStudy ProjectStore::study(long id) const
{
    Stmt q(m_db, std::string(kStudyColumns) + "WHERE id = ?");
    q.bind(1, id);
    if (!q.step())
        throw StoreError(m_path + ": no study " + std::to_string(id));
    return readStudy(q);
}

std::vector<StoredStudy> ProjectStore::studies() const
{
    std::vector<StoredStudy> out;
    Stmt q(m_db, std::string(kStudyColumns) + "ORDER BY id");
    while (q.step())
        out.push_back(readStudy(q));
    return out;
}

void ProjectStore::setStudyStatus(long id, const std::string& status, double wallSeconds)
{
    Stmt u(m_db, "UPDATE studies SET status = ?, finished = ?, wall_seconds = ? WHERE id = ?");
    u.bind(1, status).bind(2, status == "finished" ? nowIso() : std::string()).bind(3, wallSeconds).bind(4, id);
    u.step();
}

// ---- the study as it runs ---------------------------------------------------------------------

std::vector<std::vector<Scenario>> ProjectStore::scenarios(long studyId) const
{
    std::vector<std::vector<Scenario>> out;
    Stmt q(m_db, "SELECT batch, idx, x0, p, q FROM scenarios WHERE study_id = ? ORDER BY batch, idx");
    q.bind(1, studyId);
    while (q.step()) {
        const size_t b = static_cast<size_t>(q.integer(0));
        if (out.size() <= b)
            out.resize(b + 1);
        out[b].push_back(Scenario{json::parse(q.text(2)).get<std::vector<double>>(),
                                  json::parse(q.text(3)).get<std::vector<double>>(),
                                  json::parse(q.text(4)).get<std::vector<double>>()});
    }
    return out;
}

void ProjectStore::addEvaluation(long studyId, const EvalRequest& r, const BatchEvaluation& e)
{
    Stmt ins(m_db,
             "INSERT INTO evaluations (study_id, seq, pi, batch, mode, outcomes, seconds) "
             "VALUES (?, (SELECT COALESCE(MAX(seq), 0) + 1 FROM evaluations WHERE study_id = ?), ?, ?, ?, ?, ?)");
    json pi = protocol::toJson(r.pi);
    if (!r.solver.empty())
        pi["solver"] = r.solver; // a sampled solver travels with the setting
    ins.bind(1, studyId).bind(2, studyId).bind(3, pi.dump()).bind(4, r.batch);
    ins.bind(5, std::string(r.mode == EvalMode::RealTime ? "rt" : "all")).bind(6, protocol::toJson(e).dump());
    ins.bind(7, e.seconds);
    ins.step(); // autocommit: one transaction per finished evaluation
}

EvaluationCache ProjectStore::evaluations(long studyId) const
{
    EvaluationCache c;
    Stmt q(m_db, "SELECT pi, batch, mode, outcomes FROM evaluations WHERE study_id = ? ORDER BY seq");
    q.bind(1, studyId);
    while (q.step()) {
        const json pi = json::parse(q.text(0));
        EvalRequest r{protocol::designVectorFromJson(pi), static_cast<int>(q.integer(1)),
                      q.text(2) == "rt" ? EvalMode::RealTime : EvalMode::All, pi.value("solver", std::string())};
        c.insert(r, protocol::batchFromJson(json::parse(q.text(3))));
    }
    return c;
}

int ProjectStore::evaluationCount(long studyId) const
{
    Stmt q(m_db, "SELECT COUNT(*) FROM evaluations WHERE study_id = ?");
    q.bind(1, studyId);
    return q.step() ? static_cast<int>(q.integer(0)) : 0;
}

void ProjectStore::setExcludedAfterBatch(long studyId, int batch, int excluded)
{
    Stmt u(m_db, "INSERT OR REPLACE INTO exclusions (study_id, batch, excluded) VALUES (?, ?, ?)");
    u.bind(1, studyId).bind(2, batch).bind(3, excluded);
    u.step();
}

std::vector<int> ProjectStore::excludedAfterBatch(long studyId) const
{
    std::vector<int> out;
    Stmt q(m_db, "SELECT excluded FROM exclusions WHERE study_id = ? ORDER BY batch");
    q.bind(1, studyId);
    while (q.step())
        out.push_back(static_cast<int>(q.integer(0)));
    return out;
}

// ---- results ----------------------------------------------------------------------------------

void ProjectStore::saveCandidates(long studyId, const std::vector<Candidate>& candidates)
{
    Transaction t(m_db);
    Stmt del(m_db, "DELETE FROM candidates WHERE study_id = ?");
    del.bind(1, studyId);
    del.step();
    for (const Candidate& c : candidates) {
        Stmt ins(m_db, "INSERT INTO candidates (study_id, idx, status, cost, data) VALUES (?, ?, ?, ?, ?)");
        ins.bind(1, studyId).bind(2, c.index).bind(3, std::string(toString(c.status))).bind(4, c.meanCost());
        ins.bind(5, protocol::toJson(c).dump());
        ins.step();
    }
    t.commit();
}

std::vector<Candidate> ProjectStore::candidates(long studyId) const
{
    std::vector<Candidate> out;
    Stmt q(m_db, "SELECT data FROM candidates WHERE study_id = ? ORDER BY idx");
    q.bind(1, studyId);
    while (q.step())
        out.push_back(protocol::candidateFromJson(json::parse(q.text(0))));
    // Projects written before candidates recorded their solver: it was the study's.
    std::string solver;
    for (auto& c : out)
        if (c.solver.empty()) {
            if (solver.empty())
                solver = study(studyId).options.eval.solverName;
            c.solver = solver;
        }
    return out;
}

void ProjectStore::saveTrajectory(long studyId, const StoredTrajectory& t)
{
    Stmt ins(m_db, "INSERT OR REPLACE INTO trajectories (study_id, candidate, batch, scenario, data) VALUES (?, ?, ?, ?, ?)");
    ins.bind(1, studyId).bind(2, t.candidate).bind(3, t.batch).bind(4, t.scenario).bind(5, closedLoopToJson(t.result));
    ins.step();
}

std::vector<StoredTrajectory> ProjectStore::trajectories(long studyId, int candidate) const
{
    std::vector<StoredTrajectory> out;
    Stmt q(m_db, "SELECT batch, scenario, data FROM trajectories WHERE study_id = ? AND candidate = ? ORDER BY batch, scenario");
    q.bind(1, studyId).bind(2, candidate);
    while (q.step())
        out.push_back(StoredTrajectory{candidate, static_cast<int>(q.integer(0)), static_cast<int>(q.integer(1)),
                                       closedLoopFromJson(q.text(2))});
    return out;
}

} // namespace mpct
