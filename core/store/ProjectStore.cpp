#include "store/ProjectStore.h"

#include "base/Files.h"

#include "base/Machine.h"
#include "codec/Codec.h"
#include "store/ProjectFile.h"
#include "store/Schema.h"
#include "store/Sqlite.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <ctime>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace mpct {

using sql::Stmt;

static_assert(ProjectStore::kSchemaVersion == schema::kVersion &&
              ProjectStore::kApplicationId == schema::kApplicationId);

namespace {

std::string nowIso()
{
    const std::time_t t = std::time(nullptr);
    char b[32];
    std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
    return b;
}

/// quick_check, and the tables the schema version promises: before anything else is read.
void checkContents(sqlite3* db, const std::string& path, long version)
{
    auto fail = [&](const std::string& why) { throw StoreError(path + ": " + why); };
    try {
        Stmt q(db, "PRAGMA quick_check", path);
        const std::string verdict = q.step() ? q.text(0) : "no answer";
        if (verdict != "ok")
            fail("is corrupted (" + verdict + ")");
        std::set<std::string> present;
        Stmt t(db, "SELECT name FROM sqlite_master WHERE type = 'table'", path);
        while (t.step())
            present.insert(t.text(0));
        for (const std::string& table : schema::tables(static_cast<int>(version))) {
            if (!present.count(table))
                fail("is damaged: its table '" + table + "' is missing");
            // Every column the code reads and writes: a dropped one would be found only by the
            // statement that needs it, possibly after a write.
            std::set<std::string> have;
            Stmt c(db, "SELECT name FROM pragma_table_info(?)", path);
            c.bind(1, table);
            while (c.step())
                have.insert(c.text(0));
            for (const std::string& col : schema::columns(table))
                if (!have.count(col))
                    fail("is damaged: its table '" + table + "' has no column '" + col + "'");
        }
    } catch (const StoreError& e) {
        const std::string what = e.what();
        if (what.rfind(path + ": is ", 0) == 0)
            throw;
        fail("is corrupted (" + what.substr(what.find(": ") + 2) + ")");
    }
}

} // namespace

std::string ProjectStore::hashText(const std::string& text)
{
    char b[17];
    std::snprintf(b, sizeof b, "%016llx", fnv1a64(text));
    return b;
}

namespace {
/// What every writing connection sets: wait for the other connection's transaction, keep the
/// foreign keys, and sync at the WAL's checkpoints.
void configureWriter(sqlite3* db, const std::string& path)
{
    sqlite3_busy_timeout(db, 2000);
    sql::exec(db, "PRAGMA foreign_keys = ON", path);
    sql::exec(db, "PRAGMA synchronous = NORMAL", path);
}
} // namespace

ProjectStore::ProjectStore(sqlite3* db, std::string path, int version, std::shared_ptr<projectfile::WriteLock> lock)
    : m_db(db), m_path(std::move(path)), m_version(version), m_lock(std::move(lock))
{
}

ProjectStore::~ProjectStore()
{
    if (m_db)
        sqlite3_close(m_db);
}

std::unique_ptr<ProjectStore> ProjectStore::open(const std::string& path, Mode mode)
{
    auto fail = [&](const std::string& why) { throw StoreError(path + ": " + why); };
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (!exists && mode != Mode::Create)
        fail("no such project file");
    if (exists && S_ISDIR(st.st_mode))
        fail("is a directory, not a project file");
    if (exists && !S_ISREG(st.st_mode))
        fail(notRegularFile(path) + ": not a project file");
    const std::string dir = projectfile::directoryOf(path);
    const bool writable = mode != Mode::ReadOnly;
    if (writable)
        projectfile::removeDebris(path);
    if (!exists) {
        if (::access(dir.c_str(), W_OK) != 0)
            fail("cannot create the project: directory " + dir + " is not writable");
        projectfile::createEmpty(path);
    }

    // Everything that can be told from the file without SQLite first, then SQLite's own check
    // through a connection that creates nothing: a refused file is left exactly as it was.
    const projectfile::Header h = projectfile::readHeader(path);
    if (h.applicationId != kApplicationId)
        fail("is an SQLite database but not an MPC Tuner project (application_id " + std::to_string(h.applicationId) +
             ")");
    if (h.userVersion > kSchemaVersion)
        fail("was written by a newer MPC Tuner (schema " + std::to_string(h.userVersion) +
             ", this version reads up to " + std::to_string(kSchemaVersion) + ")");
    if (h.userVersion < 1)
        fail("has no schema version: not a complete MPC Tuner project");
    if (writable && ::access(path.c_str(), W_OK) != 0)
        fail("is read-only: open it read-only (list, export) or copy it to a writable place");
    if (writable && ::access(dir.c_str(), W_OK) != 0)
        fail("its directory " + dir + " is read-only (the journal cannot be written)");
    sqlite3* reader = projectfile::openForReading(path);
    try {
        checkContents(reader, path, h.userVersion);
    } catch (...) {
        sqlite3_close(reader);
        throw;
    }
    if (!writable)
        return std::unique_ptr<ProjectStore>(new ProjectStore(reader, path, static_cast<int>(h.userVersion), nullptr));
    sqlite3_close(reader);

    auto lock = std::make_unique<projectfile::WriteLock>(path);
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
        const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        fail("cannot open: " + msg);
    }
    std::unique_ptr<ProjectStore> s(new ProjectStore(db, path, static_cast<int>(h.userVersion), std::move(lock)));
    configureWriter(db, path);
    s->m_needsPreparation = !h.wal || h.userVersion < kSchemaVersion;
    return s;
}

std::unique_ptr<ProjectStore> ProjectStore::anotherConnection()
{
    prepareWrite(); // throws for a read-only store
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(m_path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
        const std::string msg = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        throw StoreError(m_path + ": cannot open a second connection: " + msg);
    }
    std::unique_ptr<ProjectStore> s(new ProjectStore(db, m_path, m_version, m_lock));
    configureWriter(db, m_path);
    return s;
}

bool ProjectStore::inUse(const std::string& path) { return projectfile::inUse(path); }

void ProjectStore::prepareWrite()
{
    if (!m_lock)
        throw StoreError(m_path + ": opened read-only");
    if (!m_needsPreparation)
        return;
    // Only now, at the first write: a file refused after it was opened stays as it was.
    sql::exec(m_db, "PRAGMA journal_mode = WAL", m_path);
    if (m_version < kSchemaVersion)
        schema::migrate(m_db, m_version, m_path);
    m_version = kSchemaVersion;
    m_needsPreparation = false;
}

template <class T>
T ProjectStore::decodeColumn(const std::string& text, const char* table, const std::string& row,
                             const char* column) const
{
    try {
        return codec::fromText<T>(text);
    } catch (const codec::DecodeError& e) {
        const std::string at = e.path.empty() ? "" : e.path[0] == '[' ? e.path : "." + e.path;
        throw StoreError(m_path + ": table " + table + ", " + row + ": " + column + at + ": " + e.message);
    }
}

// ---- problems and studies ---------------------------------------------------------------------

long ProjectStore::addProblem(const std::string& text, const std::string& file, const std::string& name)
{
    prepareWrite();
    const std::string hash = hashText(text);
    {
        // Stored once while it stays the newest; a text saved again after another is stored again,
        // so that the newest problem is always the one saved last (what a project reopens with).
        Stmt q(m_db, "SELECT id, hash, text FROM problems ORDER BY id DESC LIMIT 1", m_path);
        if (q.step() && q.text(1) == hash && q.text(2) == text)
            return q.integer(0);
    }
    Stmt ins(m_db, "INSERT INTO problems (name, text, file, hash, created) VALUES (?, ?, ?, ?, ?)", m_path);
    ins.bind(1, name).bind(2, text).bind(3, file).bind(4, hash).bind(5, nowIso());
    ins.step();
    return sqlite3_last_insert_rowid(m_db);
}

StoredProblem ProjectStore::problem(long id) const
{
    Stmt q(m_db, "SELECT id, name, text, file, hash FROM problems WHERE id = ?", m_path);
    q.bind(1, id);
    if (!q.step())
        throw StoreError(m_path + ": no problem " + std::to_string(id));
    return StoredProblem{q.integer(0), q.text(1), q.text(2), q.text(3), q.text(4)};
}

std::vector<StoredProblem> ProjectStore::problems() const
{
    std::vector<StoredProblem> out;
    Stmt q(m_db, "SELECT id, name, text, file, hash FROM problems ORDER BY id", m_path);
    while (q.step())
        out.push_back(StoredProblem{q.integer(0), q.text(1), q.text(2), q.text(3), q.text(4)});
    return out;
}

long ProjectStore::addStudy(long problemId, const StudyOptions& options,
                            const std::vector<std::vector<Scenario>>& batches)
{
    prepareWrite();
    sql::Transaction t(m_db, m_path);
    Stmt ins(m_db, "INSERT INTO studies (problem_id, options, status, machine, started) VALUES (?, ?, ?, ?, ?)",
             m_path);
    ins.bind(1, problemId).bind(2, codec::toText(options)).bind(3, std::string(toString(StudyStatus::Running)));
    ins.bind(4, machineDescription()).bind(5, nowIso());
    ins.step();
    const long id = sqlite3_last_insert_rowid(m_db);
    for (size_t b = 0; b < batches.size(); ++b)
        for (size_t i = 0; i < batches[b].size(); ++i) {
            const Scenario& s = batches[b][i];
            Stmt one(m_db, "INSERT INTO scenarios (study_id, batch, idx, x0, p, q) VALUES (?, ?, ?, ?, ?, ?)", m_path);
            one.bind(1, id).bind(2, static_cast<int>(b)).bind(3, static_cast<int>(i));
            one.bind(4, codec::toText(s.x0)).bind(5, codec::toText(s.p)).bind(6, codec::toText(s.q));
            one.step();
        }
    t.commit();
    return id;
}

namespace {
const char* kStudyColumns = "SELECT id, problem_id, options, status, machine, started, finished, wall_seconds, "
                            "(SELECT COUNT(*) FROM evaluations e WHERE e.study_id = studies.id) FROM studies ";
} // namespace

StoredStudy ProjectStore::readStudy(Stmt& q) const
{
    StoredStudy s;
    s.id = q.integer(0);
    const std::string row = "id " + std::to_string(s.id);
    s.problemId = q.integer(1);
    s.options = decodeColumn<StudyOptions>(q.text(2), "studies", row, "options");
    const auto status = tryParseEnum<StudyStatus>(q.text(3));
    if (!status)
        throw StoreError(m_path + ": table studies, " + row + ": status: unknown study status '" + q.text(3) + "' (" +
                         enumChoices<StudyStatus>() + ")");
    s.status = *status;
    s.machine = q.text(4);
    s.started = q.text(5);
    s.finished = q.text(6);
    s.wallSeconds = q.real(7);
    s.evaluations = static_cast<int>(q.integer(8));
    return s;
}

StoredStudy ProjectStore::study(long id) const
{
    Stmt q(m_db, std::string(kStudyColumns) + "WHERE id = ?", m_path);
    q.bind(1, id);
    if (!q.step())
        throw StoreError(m_path + ": no study " + std::to_string(id));
    return readStudy(q);
}

std::vector<StoredStudy> ProjectStore::studies() const
{
    std::vector<StoredStudy> out;
    Stmt q(m_db, std::string(kStudyColumns) + "ORDER BY id", m_path);
    while (q.step())
        out.push_back(readStudy(q));
    return out;
}

void ProjectStore::setStudyStatus(long id, StudyStatus status, double sessionSeconds)
{
    prepareWrite();
    Stmt u(m_db, "UPDATE studies SET status = ?, finished = ?, wall_seconds = wall_seconds + ? WHERE id = ?", m_path);
    u.bind(1, std::string(toString(status))).bind(2, status == StudyStatus::Finished ? nowIso() : std::string());
    u.bind(3, sessionSeconds).bind(4, id);
    u.step();
}

void ProjectStore::addStudySeconds(long id, double seconds)
{
    prepareWrite();
    Stmt u(m_db, "UPDATE studies SET wall_seconds = wall_seconds + ? WHERE id = ?", m_path);
    u.bind(1, seconds).bind(2, id);
    u.step();
}

// ---- the study as it runs ---------------------------------------------------------------------

std::vector<std::vector<Scenario>> ProjectStore::scenarios(long studyId) const
{
    std::vector<std::vector<Scenario>> out;
    Stmt q(m_db, "SELECT batch, idx, x0, p, q FROM scenarios WHERE study_id = ? ORDER BY batch, idx", m_path);
    q.bind(1, studyId);
    while (q.step()) {
        const long b = q.integer(0), i = q.integer(1);
        const std::string row =
            "study " + std::to_string(studyId) + ", batch " + std::to_string(b) + ", idx " + std::to_string(i);
        if (b < 0 || b >= 1000000 ||
            i != static_cast<long>(b < static_cast<long>(out.size()) ? out[static_cast<size_t>(b)].size() : 0))
            throw StoreError(m_path + ": table scenarios, " + row +
                             ": out of sequence (batches and indices must count up from 0)");
        if (out.size() <= static_cast<size_t>(b))
            out.resize(static_cast<size_t>(b) + 1);
        out[static_cast<size_t>(b)].push_back(
            Scenario{decodeColumn<std::vector<double>>(q.text(2), "scenarios", row, "x0"),
                     decodeColumn<std::vector<double>>(q.text(3), "scenarios", row, "p"),
                     decodeColumn<std::vector<double>>(q.text(4), "scenarios", row, "q")});
    }
    return out;
}

void ProjectStore::addEvaluations(long studyId, const std::vector<EvaluationRow>& rows)
{
    prepareWrite();
    sql::Transaction t(m_db, m_path);
    Stmt ins(m_db,
             "INSERT INTO evaluations (study_id, seq, pi, batch, mode, outcomes, seconds) "
             "VALUES (?, (SELECT COALESCE(MAX(seq), 0) + 1 FROM evaluations WHERE study_id = ?), ?, ?, ?, ?, ?)",
             m_path);
    for (const auto& [r, e] : rows) {
        ins.reset();
        nlohmann::json pi = codec::encode(r.pi);
        pi["solver"] = toString(r.solver); // the setting's solver travels with it
        ins.bind(1, studyId).bind(2, studyId).bind(3, pi.dump()).bind(4, r.batch);
        ins.bind(5, std::string(toString(r.mode))).bind(6, codec::toText(e));
        ins.bind(7, e.seconds);
        ins.step();
    }
    t.commit();
}

EvaluationCache ProjectStore::evaluations(long studyId) const
{
    EvaluationCache c;
    forEachEvaluation(studyId, [&](long, const EvalRequest& r, const BatchEvaluation& e) { c.insert(r, e); });
    return c;
}

void ProjectStore::forEachEvaluation(
    long studyId, const std::function<void(long seq, const EvalRequest&, const BatchEvaluation&)>& visit) const
{
    std::optional<SolverKind> studySolver; // what evaluations written before solvers were recorded used
    Stmt q(m_db, "SELECT seq, pi, batch, mode, outcomes FROM evaluations WHERE study_id = ? ORDER BY seq", m_path);
    q.bind(1, studyId);
    while (q.step()) {
        const std::string row = "study " + std::to_string(studyId) + ", seq " + std::to_string(q.integer(0));
        auto fail = [&](const std::string& what) {
            throw StoreError(m_path + ": table evaluations, " + row + ": " + what);
        };
        nlohmann::json pi = nlohmann::json::parse(q.text(1), nullptr, false);
        if (!pi.is_object())
            fail("pi: not a JSON object");
        EvalRequest r;
        if (pi.contains("solver")) {
            const auto s =
                pi["solver"].is_string() ? tryParseEnum<SolverKind>(pi["solver"].get<std::string>()) : std::nullopt;
            if (!s)
                fail("pi.solver: unknown solver " + pi["solver"].dump() + " (" + enumChoices<SolverKind>() + ")");
            r.solver = *s;
            pi.erase("solver");
        } else {
            if (!studySolver)
                studySolver = study(studyId).options.eval.solverKind;
            r.solver = *studySolver;
        }
        r.pi = decodeColumn<DesignVector>(pi.dump(), "evaluations", row, "pi");
        r.batch = static_cast<int>(q.integer(2));
        const auto mode = tryParseEnum<EvalMode>(q.text(3));
        if (!mode)
            fail("mode: unknown evaluation mode '" + q.text(3) + "' (" + enumChoices<EvalMode>() + ")");
        r.mode = *mode;
        visit(q.integer(0), r, decodeColumn<BatchEvaluation>(q.text(4), "evaluations", row, "outcomes"));
    }
}

int ProjectStore::evaluationCount(long studyId) const
{
    Stmt q(m_db, "SELECT COUNT(*) FROM evaluations WHERE study_id = ?", m_path);
    q.bind(1, studyId);
    return q.step() ? static_cast<int>(q.integer(0)) : 0;
}

void ProjectStore::setExcludedAfterBatch(long studyId, int batch, int excluded)
{
    prepareWrite();
    Stmt u(m_db, "INSERT OR REPLACE INTO exclusions (study_id, batch, excluded) VALUES (?, ?, ?)", m_path);
    u.bind(1, studyId).bind(2, batch).bind(3, excluded);
    u.step();
}

std::vector<int> ProjectStore::excludedAfterBatch(long studyId) const
{
    std::vector<int> out;
    Stmt q(m_db, "SELECT excluded FROM exclusions WHERE study_id = ? ORDER BY batch", m_path);
    q.bind(1, studyId);
    while (q.step())
        out.push_back(static_cast<int>(q.integer(0)));
    return out;
}

// ---- results ----------------------------------------------------------------------------------

void ProjectStore::saveCandidates(long studyId, const std::vector<Candidate>& candidates)
{
    prepareWrite();
    sql::Transaction t(m_db, m_path);
    Stmt del(m_db, "DELETE FROM candidates WHERE study_id = ?", m_path);
    del.bind(1, studyId);
    del.step();
    for (const Candidate& c : candidates) {
        Stmt ins(m_db, "INSERT INTO candidates (study_id, idx, status, cost, data) VALUES (?, ?, ?, ?, ?)", m_path);
        ins.bind(1, studyId).bind(2, c.index).bind(3, std::string(toString(c.status))).bind(4, c.meanCost());
        ins.bind(5, codec::toText(c));
        ins.step();
    }
    t.commit();
}

std::vector<Candidate> ProjectStore::candidates(long studyId) const
{
    std::vector<Candidate> out;
    std::optional<SolverKind> studySolver;
    Stmt q(m_db, "SELECT idx, data FROM candidates WHERE study_id = ? ORDER BY idx", m_path);
    q.bind(1, studyId);
    while (q.step()) {
        const std::string row = "study " + std::to_string(studyId) + ", idx " + std::to_string(q.integer(0));
        nlohmann::json j = nlohmann::json::parse(q.text(1), nullptr, false);
        // Projects written before candidates recorded their solver: it was the study's.
        if (j.is_object() && !j.contains("solver")) {
            if (!studySolver)
                studySolver = study(studyId).options.eval.solverKind;
            j["solver"] = toString(*studySolver);
        }
        out.push_back(decodeColumn<Candidate>(j.is_discarded() ? q.text(1) : j.dump(), "candidates", row, "data"));
    }
    return out;
}

void ProjectStore::saveTrajectory(long studyId, const StoredTrajectory& t)
{
    prepareWrite();
    Stmt ins(m_db,
             "INSERT OR REPLACE INTO trajectories (study_id, candidate, batch, scenario, data) VALUES (?, ?, ?, ?, ?)",
             m_path);
    ins.bind(1, studyId).bind(2, t.candidate).bind(3, t.batch).bind(4, t.scenario).bind(5, codec::toText(t.result));
    ins.step();
}

std::vector<StoredTrajectory> ProjectStore::trajectories(long studyId, int candidate) const
{
    std::vector<StoredTrajectory> out;
    if (m_version < 2)
        return out; // a first-release file opened read-only: no trajectories were kept
    Stmt q(
        m_db,
        "SELECT batch, scenario, data FROM trajectories WHERE study_id = ? AND candidate = ? ORDER BY batch, scenario",
        m_path);
    q.bind(1, studyId).bind(2, candidate);
    while (q.step()) {
        const int b = static_cast<int>(q.integer(0)), s = static_cast<int>(q.integer(1));
        const std::string row = "study " + std::to_string(studyId) + ", candidate " + std::to_string(candidate) +
                                ", batch " + std::to_string(b) + ", scenario " + std::to_string(s);
        out.push_back(
            StoredTrajectory{candidate, b, s, decodeColumn<ClosedLoopResult>(q.text(2), "trajectories", row, "data")});
    }
    return out;
}

} // namespace mpct
