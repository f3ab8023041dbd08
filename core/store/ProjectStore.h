#pragma once
/// \file ProjectStore.h
/// The project file (.mpcproj): one SQLite database holding problem documents, studies, their
/// scenarios, every evaluation run, candidates, the exclusion sequence and trajectories
/// (tables: Schema.h; the file itself: ProjectFile.h; payloads: codec/Codec.h).
///
/// Crash safety: every finished evaluation is committed in its own transaction (WAL journal),
/// so the file is at any instant a consistent prefix of the study; a resumed study replays the
/// design algorithm with the stored outcomes and recomputes nothing.
///
/// Refusals never modify the file: a missing file, a file that is not SQLite, a foreign SQLite
/// file (application_id), a newer schema, a truncated or corrupted file, a missing table, a
/// read-only location, or a project another process is writing to; and a payload that does
/// not decode is refused naming the file, the table and the row.

#include "design/Study.h"
#include "store/StoreError.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace mpct {

namespace projectfile {
class WriteLock;
}
namespace sql {
class Stmt;
}

enum class StudyStatus { Running, Interrupted, Finished };

template <>
struct EnumNames<StudyStatus> {
    static constexpr const char* what = "study status";
    static constexpr std::pair<StudyStatus, const char*> names[] = {{StudyStatus::Running, "running"},
                                                                    {StudyStatus::Interrupted, "interrupted"},
                                                                    {StudyStatus::Finished, "finished"}};
};

/// Stored row of `problems`.
struct StoredProblem {
    long id = 0;
    std::string name;
    std::string text; ///< the document, so that a study can be re-run exactly
    std::string file; ///< where it was read from (a label)
    std::string hash; ///< fnv1a64 of the text, hex
};

/// Stored row of `studies`.
struct StoredStudy {
    long id = 0;
    long problemId = 0;
    StudyOptions options;
    StudyStatus status = StudyStatus::Running;
    std::string machine;           ///< host, CPU, cores
    std::string started, finished; ///< ISO 8601 UTC
    double wallSeconds = 0.0;
    int evaluations = 0; ///< stored evaluations
};

/// A closed-loop trajectory kept for the charts.
struct StoredTrajectory {
    int candidate = 0, batch = 0, scenario = 0;
    ClosedLoopResult result;
};

class ProjectStore {
public:
    enum class Mode { ReadOnly, ReadWrite, Create };

    /// Opens (or with Create, creates if missing) a project. Throws StoreError with a message
    /// that names the file and the cause.
    static std::unique_ptr<ProjectStore> open(const std::string& path, Mode mode);
    /// A second connection to this writable project, for another thread of this process: it
    /// shares this one's write lock (other processes stay out) and writes as it does; WAL lets
    /// one connection write while the other reads. Prepares the file for writing first (WAL,
    /// schema), so that the two never both migrate it. Throws StoreError for a read-only store.
    std::unique_ptr<ProjectStore> anotherConnection();
    ~ProjectStore();
    ProjectStore(const ProjectStore&) = delete;
    ProjectStore& operator=(const ProjectStore&) = delete;

    static constexpr int kSchemaVersion = 3;
    static constexpr int kApplicationId = 0x4D504354; // "MPCT"

    const std::string& path() const { return m_path; }
    bool writable() const { return m_lock != nullptr; }
    /// The file's schema version (brought to kSchemaVersion by the first write).
    int schemaVersion() const { return m_version; }

    // ---- problems and studies ----
    /// The id of `text` as the newest problem: the newest's if it is that text, else a new one
    /// (so problems().back() is always the text saved last).
    long addProblem(const std::string& text, const std::string& file, const std::string& name);
    StoredProblem problem(long id) const;
    std::vector<StoredProblem> problems() const;
    long addStudy(long problemId, const StudyOptions& options, const std::vector<std::vector<Scenario>>& batches);
    StoredStudy study(long id) const;
    std::vector<StoredStudy> studies() const;
    /// The study's status after a session that ran it for `sessionSeconds`: they add to the time
    /// of its earlier sessions (a study interrupted and resumed twice took all three).
    void setStudyStatus(long id, StudyStatus status, double sessionSeconds);
    /// Adds work time to the study's recorded time as it runs, so that a study killed at any
    /// instant keeps the time of every round it committed.
    void addStudySeconds(long id, double seconds);

    // ---- the study as it runs ----
    std::vector<std::vector<Scenario>> scenarios(long studyId) const;
    /// Finished evaluations, in one transaction with one prepared statement: a row costs a third
    /// of what it did with one transaction each (EvaluationWriter hands them over in groups).
    struct EvaluationRow {
        EvalRequest request;
        BatchEvaluation outcome;
    };
    void addEvaluations(long studyId, const std::vector<EvaluationRow>& rows);
    /// Every stored evaluation, ready to pre-fill a resumed study's cache.
    EvaluationCache evaluations(long studyId) const;
    /// Every stored evaluation in order, with its row's sequence number.
    void forEachEvaluation(
        long studyId, const std::function<void(long seq, const EvalRequest&, const BatchEvaluation&)>& visit) const;
    int evaluationCount(long studyId) const;
    void setExcludedAfterBatch(long studyId, int batch, int excluded);
    std::vector<int> excludedAfterBatch(long studyId) const;

    // ---- results ----
    /// Replaces the study's candidates (one transaction).
    void saveCandidates(long studyId, const std::vector<Candidate>& candidates);
    std::vector<Candidate> candidates(long studyId) const;
    void saveTrajectory(long studyId, const StoredTrajectory& t);
    std::vector<StoredTrajectory> trajectories(long studyId, int candidate) const;

    /// True when another process holds the project open for writing (a study is running).
    static bool inUse(const std::string& path);

    /// fnv1a64 of `text`, as 16 hex digits.
    static std::string hashText(const std::string& text);

private:
    ProjectStore(sqlite3* db, std::string path, int version, std::shared_ptr<projectfile::WriteLock> lock);
    /// A payload of `table`'s `row` decoded, or a StoreError naming the file, table and row.
    template <class T>
    T decodeColumn(const std::string& text, const char* table, const std::string& row, const char* column) const;
    StoredStudy readStudy(sql::Stmt& q) const;
    /// Before the first write: WAL journal and the current schema (nothing is changed before).
    void prepareWrite();

    sqlite3* m_db = nullptr;
    std::string m_path;
    int m_version; ///< schema version (a read-only file is not migrated)
    /// Held while writable; shared by the connections of one process (anotherConnection).
    std::shared_ptr<projectfile::WriteLock> m_lock;
    bool m_needsPreparation = false;
};

} // namespace mpct
