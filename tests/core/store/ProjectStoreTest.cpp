// The project file: round trips of every stored type, each bad-file case refused without
// touching the file, migration of an older schema, one writer at a time, and exports that
// parse back.
#include "store/ProjectStore.h"
#include "codec/Codec.h"
#include "export/Export.h"
#include "problem/ProblemReader.h"
#include "store/EvaluationWriter.h"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

using namespace mpct;
namespace fs = std::filesystem;

namespace {

std::string tmpDir()
{
    const std::string d = std::string(MPCT_BINARY_DIR) + "/tests/store_tmp";
    fs::create_directories(d);
    return d;
}

int run(const std::string& cmd);

std::string freshPath(const std::string& name)
{
    const std::string p = tmpDir() + "/" + name;
    // A test that failed half-way may have left the file immutable (see makeReadOnly).
    if (fs::exists(p))
        run("chattr -i '" + p + "'");
    for (const char* ext : {"", "-wal", "-shm"})
        fs::remove(p + ext);
    return p;
}

std::string slurp(const std::string& path)
{
    std::ifstream f(path, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string problemText() { return slurp(std::string(MPCT_SOURCE_DIR) + "/resources/examples/pvtol.toml"); }

StudyOptions someOptions()
{
    StudyOptions o;
    o.nTrials = 3;
    o.nBatches = 2;
    o.batchSize = 2;
    o.eps = 0.2;
    o.seed = 7;
    o.scenarioSeed = 9;
    o.bounds.kappaMax = 6;
    o.bounds.logPenalties = true;
    o.eval.sim.devAcc = 2.5;
    o.eval.sim.nominalModel = true;
    o.eval.solver.hessian = HessianMode::LimitedMemory;
    o.eval.clock = ClockKind::Model;
    o.certification = CertificationBound::Exact;
    o.alphaSearch = AlphaSearch::Admissible;
    o.delta = 1e-4;
    return o;
}

std::vector<std::vector<Scenario>> someBatches()
{
    return {{Scenario{{1, 2, 3, 4, 5, 6}, {0.04, 1.1}, {0.1, 0.2, 1, 3.14}},
             Scenario{{-1, 0.5, 0, 0, 0, 0.1}, {0.05, 0.9}, {0, 0, 1, 3}}},
            {Scenario{{0.3, 0.1, 0.2, 0, 0, 0}, {0.041, 1.0}, {-0.5, 0.5, 1, 3.1}},
             Scenario{{0, 0, 0, 0, 0, 0}, {0.04, 1}, {0, 0, 1, 3}}}};
}

int run(const std::string& cmd) { return std::system((cmd + " > /dev/null 2>&1").c_str()); }

/// Makes `path` read-only even for root (CI runs as root, which ignores permission bits):
/// permission bits first, the immutable attribute if that was not enough. False if neither works.
bool makeReadOnly(const std::string& path, bool directory)
{
    ::chmod(path.c_str(), directory ? 0555 : 0444);
    if (::access(path.c_str(), W_OK) != 0)
        return true;
    run("chattr +i '" + path + "'");
    return ::access(path.c_str(), W_OK) != 0;
}

void makeWritable(const std::string& path, bool directory)
{
    run("chattr -i '" + path + "'");
    ::chmod(path.c_str(), directory ? 0755 : 0644);
}

void expectRefused(const std::string& path, ProjectStore::Mode mode, const std::string& fragment)
{
    const bool existed = fs::exists(path);
    const std::string before = existed ? ProjectStore::hashText(slurp(path)) : std::string();
    try {
        ProjectStore::open(path, mode);
        ADD_FAILURE() << path << ": expected a refusal containing '" << fragment << "'";
    } catch (const StoreError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << "the message names the file: " << e.what();
    }
    EXPECT_EQ(fs::exists(path), existed);
    if (existed) {
        EXPECT_EQ(ProjectStore::hashText(slurp(path)), before) << "a refused file must not change";
    }
}

} // namespace

TEST(ProjectStore, RoundTripOfEveryStoredType)
{
    const std::string path = freshPath("roundtrip.mpcproj");
    const StudyOptions o = someOptions();
    long sid;
    EvalRequest req{DesignVector::parse("kappa=3,mu_d=0.25,N_pred=7,n_ctr=4,rho_f=12.5,rho_cstr=3e5,max_iter=9"),
                    1,
                    EvalMode::All,
                    {}};
    BatchEvaluation ev;
    ScenarioOutcome a;
    a.realTime = true;
    a.constraints = false;
    a.contraction = true;
    a.cRT = -0.123456789012345;
    a.cGamma = 0.5;
    a.cCstr = 0.25;
    a.cost = 1234.5678;
    ScenarioOutcome b = a;
    b.failed = true;
    b.failure = "non-finite state at t = 0.2 s";
    ev.scenarios = {a, b};
    Candidate c;
    c.index = 2;
    c.sigma = {-3, 1, 2, -10, 10, 4, -1};
    c.status = Candidate::Status::Excluded;
    c.alphaHat = 0.625;
    c.pi = req.pi;
    c.cumulatedCost = 99.5;
    c.scenariosPassed = 4;
    c.batchesPassed = 2;
    c.worstCRT = -0.1;
    c.worstCGamma = -0.2;
    c.worstCCstr = 0.05;
    c.exclusion = Exclusion{1, 0, Condition::Constraints, {}, 0.625};
    c.dichotomyEvaluations = 5;
    ClosedLoopResult traj;
    traj.t = {0, 0.02};
    traj.x = {{1, 2}, {3, 4}};
    traj.u = {{5}, {6}};
    traj.violation = {0, 0.01};
    traj.tSolver = {0.001};
    traj.Jol = {10.5};
    traj.iterations = {7};
    traj.status = {SolveStatus::MaxIterations};
    traj.m = 1;
    traj.budget = 0.02;
    traj.contraction = false;
    traj.cRT = -0.95;
    traj.cost = 3.25;
    traj.clock = ClockKind::Model;
    {
        auto s = ProjectStore::open(path, ProjectStore::Mode::Create);
        EXPECT_EQ(s->schemaVersion(), ProjectStore::kSchemaVersion);
        const long pid = s->addProblem(problemText(), "pvtol.toml", "PVTOL");
        EXPECT_EQ(s->addProblem(problemText(), "elsewhere.toml", "PVTOL"), pid) << "same text stored once";
        // Saved A, then B, then A again: the project reopens with A, the one saved last.
        const long other = s->addProblem(problemText() + "# edited\n", "pvtol.toml", "PVTOL");
        EXPECT_NE(other, pid);
        const long again = s->addProblem(problemText(), "pvtol.toml", "PVTOL");
        EXPECT_GT(again, other);
        EXPECT_EQ(s->problems().back().text, problemText());
        sid = s->addStudy(pid, o, someBatches());
        s->addEvaluations(sid, {{req, ev}});
        s->setExcludedAfterBatch(sid, 0, 1);
        s->setExcludedAfterBatch(sid, 1, 2);
        s->saveCandidates(sid, {c});
        s->saveTrajectory(sid, StoredTrajectory{2, 0, 1, traj});
        s->setStudyStatus(sid, StudyStatus::Interrupted, 10.0);
        s->setStudyStatus(sid, StudyStatus::Finished, 2.5); // resumed: its sessions add up
    }
    auto s = ProjectStore::open(path, ProjectStore::Mode::ReadOnly);
    const StoredProblem p = s->problems().at(0);
    EXPECT_EQ(p.text, problemText());
    EXPECT_EQ(p.hash, ProjectStore::hashText(problemText()));
    const StoredStudy st = s->study(sid);
    EXPECT_EQ(codec::toText(st.options), codec::toText(o));
    EXPECT_EQ(st.options.bounds, o.bounds);
    EXPECT_EQ(st.options.alphaSearch, AlphaSearch::Admissible);
    EXPECT_EQ(st.status, StudyStatus::Finished);
    EXPECT_DOUBLE_EQ(st.wallSeconds, 12.5);
    EXPECT_EQ(st.evaluations, 1);
    EXPECT_FALSE(st.machine.empty());
    EXPECT_EQ(s->scenarios(sid), someBatches());
    const EvaluationCache cache = s->evaluations(sid);
    ASSERT_NE(cache.find(req), nullptr);
    EXPECT_EQ(*cache.find(req), ev);
    EXPECT_EQ(s->excludedAfterBatch(sid), (std::vector<int>{1, 2}));
    const Candidate back = s->candidates(sid).at(0);
    EXPECT_EQ(back.sigma, c.sigma);
    EXPECT_EQ(back.status, c.status);
    EXPECT_EQ(back.pi, c.pi);
    EXPECT_EQ(back.exclusion.condition, Condition::Constraints);
    EXPECT_EQ(back.exclusion.batch, 1);
    EXPECT_DOUBLE_EQ(back.cumulatedCost, 99.5);
    EXPECT_EQ(back.dichotomyEvaluations, 5);
    const auto trajs = s->trajectories(sid, 2);
    ASSERT_EQ(trajs.size(), 1u);
    EXPECT_EQ(trajs[0].scenario, 1);
    EXPECT_EQ(codec::toText(trajs[0].result), codec::toText(traj));
    EXPECT_EQ(trajs[0].result.status, traj.status);
}

TEST(ProjectStore, BadFilesAreRefusedAndLeftUntouched)
{
    const std::string dir = tmpDir();
    expectRefused(dir + "/missing.mpcproj", ProjectStore::Mode::ReadOnly, "no such project file");
    expectRefused(dir + "/missing.mpcproj", ProjectStore::Mode::ReadWrite, "no such project file");

    const std::string text = freshPath("text.mpcproj");
    std::ofstream(text) << "name = \"PVTOL\"\n";
    expectRefused(text, ProjectStore::Mode::Create, "not an SQLite database");

    const std::string empty = freshPath("empty.mpcproj");
    std::ofstream(empty).flush();
    expectRefused(empty, ProjectStore::Mode::ReadWrite, "is empty");

    // A foreign SQLite database.
    const std::string foreign = freshPath("foreign.mpcproj");
    {
        sqlite3* db = nullptr;
        sqlite3_open(foreign.c_str(), &db);
        sqlite3_exec(db, "CREATE TABLE t (x); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    expectRefused(foreign, ProjectStore::Mode::ReadWrite, "not an MPC Tuner project (application_id 0)");

    // A project from a newer version.
    const std::string newer = freshPath("newer.mpcproj");
    ProjectStore::open(newer, ProjectStore::Mode::Create).reset();
    {
        sqlite3* db = nullptr;
        sqlite3_open(newer.c_str(), &db);
        sqlite3_exec(db, "PRAGMA journal_mode = DELETE; PRAGMA user_version = 99;", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    expectRefused(newer, ProjectStore::Mode::ReadWrite, "newer MPC Tuner (schema 99");

    // Truncated and corrupted copies of a real project.
    const std::string good = freshPath("good.mpcproj");
    {
        auto s = ProjectStore::open(good, ProjectStore::Mode::Create);
        const long pid = s->addProblem(problemText(), "pvtol.toml", "PVTOL");
        const long sid = s->addStudy(pid, someOptions(), someBatches());
        for (int i = 0; i < 200; ++i)
            s->setExcludedAfterBatch(sid, i, i);
    }
    {
        sqlite3* db = nullptr;
        sqlite3_open(good.c_str(), &db);
        sqlite3_exec(db, "PRAGMA journal_mode = DELETE;", nullptr, nullptr, nullptr);
        sqlite3_close(db);
    }
    const std::string bytes = slurp(good);
    ASSERT_GT(bytes.size(), 8192u);
    const std::string truncated = freshPath("truncated.mpcproj");
    std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 2 + 100);
    expectRefused(truncated, ProjectStore::Mode::ReadWrite, "corrupted");
    const std::string corrupted = freshPath("corrupted.mpcproj");
    std::string damaged = bytes;
    // Overwrite the b-tree page headers of the second and third pages (page type, cell
    // counts, pointers): the schema still loads, the tables do not.
    for (size_t page : {1u, 2u})
        for (size_t i = 0; i < 12; ++i)
            damaged[page * 4096 + i] = static_cast<char>(0xA5);
    std::ofstream(corrupted, std::ios::binary) << damaged;
    expectRefused(corrupted, ProjectStore::Mode::ReadWrite, "corrupted");

    // Read-only file: refused for writing, still readable.
    const std::string ro = freshPath("readonly.mpcproj");
    std::ofstream(ro, std::ios::binary) << bytes;
    ASSERT_TRUE(makeReadOnly(ro, false)) << "cannot make a file read-only here";
    expectRefused(ro, ProjectStore::Mode::ReadWrite, "read-only");
    EXPECT_NO_THROW(ProjectStore::open(ro, ProjectStore::Mode::ReadOnly)->problems());
    makeWritable(ro, false);
}

TEST(ProjectStore, ReadOnlyDirectoryIsRefusedWithoutCreatingAnything)
{
    const std::string dir = tmpDir() + "/locked_dir";
    fs::create_directories(dir);
    makeWritable(dir, true);
    const std::string inside = dir + "/existing.mpcproj";
    fs::remove(inside);
    ProjectStore::open(inside, ProjectStore::Mode::Create).reset();
    ASSERT_TRUE(makeReadOnly(dir, true)) << "cannot make a directory read-only here";
    expectRefused(dir + "/new.mpcproj", ProjectStore::Mode::Create, "not writable");
    // An existing project in a read-only directory: its journal cannot be written.
    expectRefused(inside, ProjectStore::Mode::ReadWrite, "read-only");
    EXPECT_NO_THROW(ProjectStore::open(inside, ProjectStore::Mode::ReadOnly)->studies());
    makeWritable(dir, true);
}

TEST(ProjectStore, ANewProjectIgnoresTheJournalsOfADeletedOne)
{
    // A project deleted without its -wal, then created again under its name: the stale log must
    // not be replayed into the new file.
    const std::string path = freshPath("reborn.mpcproj"), other = freshPath("other.mpcproj");
    {
        auto s = ProjectStore::open(other, ProjectStore::Mode::Create);
        for (int i = 0; i < 20; ++i)
            s->addProblem(problemText() + "# " + std::to_string(i), "pvtol.toml", "PVTOL");
        ASSERT_TRUE(std::filesystem::exists(other + "-wal"));
        std::filesystem::copy_file(other + "-wal", path + "-wal");
        std::filesystem::copy_file(other + "-shm", path + "-shm");
    }
    auto s = ProjectStore::open(path, ProjectStore::Mode::Create);
    EXPECT_TRUE(s->problems().empty());
    EXPECT_NO_THROW(s->addProblem(problemText(), "pvtol.toml", "PVTOL"));
    s.reset();
    EXPECT_EQ(ProjectStore::open(path, ProjectStore::Mode::ReadOnly)->problems().size(), 1u);
}

TEST(ProjectStore, OlderSchemaIsMigrated)
{
    const std::string path = freshPath("old.mpcproj");
    {
        auto s = ProjectStore::open(path, ProjectStore::Mode::Create);
        s->addProblem(problemText(), "pvtol.toml", "PVTOL");
    }
    { // make it a version-1 file: no trajectories table
        sqlite3* db = nullptr;
        sqlite3_open(path.c_str(), &db);
        ASSERT_EQ(sqlite3_exec(db, "DROP TABLE trajectories; PRAGMA user_version = 1;", nullptr, nullptr, nullptr),
                  SQLITE_OK);
        sqlite3_close(db);
    }
    auto s = ProjectStore::open(path, ProjectStore::Mode::ReadWrite);
    EXPECT_EQ(s->schemaVersion(), 1); // nothing changes before the first write
    EXPECT_EQ(s->problems().size(), 1u);
    s->addProblem(problemText(), "pvtol.toml", "PVTOL"); // the first write migrates
    EXPECT_EQ(s->schemaVersion(), ProjectStore::kSchemaVersion);
    EXPECT_NO_THROW(s->trajectories(1, 0));
    s.reset();
    EXPECT_EQ(ProjectStore::open(path, ProjectStore::Mode::ReadOnly)->schemaVersion(), ProjectStore::kSchemaVersion);
}

TEST(ProjectStore, OneWriterAtATime)
{
    const std::string path = freshPath("busy.mpcproj");
    auto first = ProjectStore::open(path, ProjectStore::Mode::Create);
    EXPECT_TRUE(ProjectStore::inUse(path));
    expectRefused(path, ProjectStore::Mode::ReadWrite, "in use by another MPC Tuner process");
    EXPECT_NO_THROW(ProjectStore::open(path, ProjectStore::Mode::ReadOnly)); // readers are fine
    first.reset();
    EXPECT_FALSE(ProjectStore::inUse(path));
    EXPECT_NO_THROW(ProjectStore::open(path, ProjectStore::Mode::ReadWrite));
}

TEST(ProjectStore, ASecondConnectionWritesUnderTheSameLockWhileTheFirstReads)
{
    const std::string path = freshPath("two-connections.mpcproj");
    auto window = ProjectStore::open(path, ProjectStore::Mode::Create);
    auto job = window->anotherConnection();
    EXPECT_TRUE(job->writable());
    // Written through one connection, read through the other (WAL: committed rows are seen).
    const long id = job->addProblem("name = \"a\"", "a.toml", "a");
    ASSERT_EQ(window->problems().size(), 1u);
    EXPECT_EQ(window->problems().front().id, id);
    window->addProblem("name = \"b\"", "b.toml", "b");
    EXPECT_EQ(job->problems().size(), 2u);
    // Other processes stay out while either holds the lock, even after the first one closed.
    window.reset();
    EXPECT_TRUE(ProjectStore::inUse(path));
    expectRefused(path, ProjectStore::Mode::ReadWrite, "in use by another MPC Tuner process");
    job.reset();
    EXPECT_FALSE(ProjectStore::inUse(path));
    auto reader = ProjectStore::open(path, ProjectStore::Mode::ReadOnly);
    EXPECT_THROW(reader->anotherConnection(), StoreError);
}

TEST(EvaluationWriter, WritesEverythingInOrderFromItsOwnThreadAndConnection)
{
    const std::string path = freshPath("writer.mpcproj");
    auto job = ProjectStore::open(path, ProjectStore::Mode::Create);
    auto window = job->anotherConnection(); // a reader of the file, as the workbench's views are
    const long sid = job->addStudy(job->addProblem(problemText(), "pvtol.toml", "PVTOL"), someOptions(), someBatches());
    auto request = [](int k) {
        return EvalRequest{DesignVector::parse("kappa=2,mu_d=0.5,N_pred=" + std::to_string(4 + k) +
                                               ",n_ctr=3,rho_f=10,rho_cstr=1e6,max_iter=8"),
                           0};
    };
    auto outcome = [](int k) {
        BatchEvaluation e;
        ScenarioOutcome o;
        o.cost = k;
        e.scenarios.push_back(o);
        return e;
    };
    {
        EvaluationWriter writer(*job, sid);
        for (int k = 0; k < 200; ++k)
            writer.add(request(k), outcome(k));
        writer.flush();
        EXPECT_EQ(window->evaluationCount(sid), 200) << "flush returns once all of it is committed";
        for (int k = 200; k < 250; ++k)
            writer.add(request(k), outcome(k));
    } // the destructor writes what is still queued
    EXPECT_EQ(window->evaluationCount(sid), 250);
    int next = 0;
    window->forEachEvaluation(sid, [&](long seq, const EvalRequest& r, const BatchEvaluation& e) {
        EXPECT_EQ(seq, next + 1);
        EXPECT_EQ(r.pi.N_pred, 4 + next) << "in the order they were added";
        EXPECT_EQ(e, outcome(next));
        ++next;
    });
    EXPECT_EQ(next, 250);

    // A write that fails (no such study: the foreign key refuses it) reaches the study's thread.
    {
        EvaluationWriter writer(*job, sid + 100);
        writer.add(request(1), outcome(1));
        EXPECT_THROW(writer.flush(), StoreError);
        EXPECT_THROW(writer.add(request(2), outcome(2)), StoreError);
    } // and the destructor does not throw
    EXPECT_EQ(window->evaluationCount(sid), 250) << "nothing else changed";
    auto reader = ProjectStore::open(path, ProjectStore::Mode::ReadOnly);
    EXPECT_THROW(EvaluationWriter(*reader, sid), StoreError);
}

TEST(Export, FormatsParseBack)
{
    ReadResult rr = readProblem(problemText(), "pvtol.toml");
    ASSERT_TRUE(rr.problem);
    const StudyOptions o = someOptions();
    std::vector<Candidate> cands(3);
    for (int i = 0; i < 3; ++i) {
        Candidate& c = cands[static_cast<size_t>(i)];
        c.index = i;
        c.status = i == 1 ? Candidate::Status::Excluded : Candidate::Status::Admissible;
        c.pi = DesignVector::parse("kappa=" + std::to_string(i + 2) +
                                   ",mu_d=0.5,N_pred=10,n_ctr=4,rho_f=10,rho_cstr=1e6,max_iter=10");
        c.cumulatedCost = 100.0 - 10 * i;
        c.scenariosPassed = 4;
    }
    ExportContext ctx{*rr.problem, ProjectStore::hashText(problemText()), 1, o, 4, 0.7, 0, "p.mpcproj"};

    const auto j = nlohmann::json::parse(exportSettingJson(ctx, cands[2]));
    EXPECT_EQ(j["problem"], "PVTOL");
    EXPECT_EQ(j["setting"]["kappa"], 4);
    EXPECT_EQ(j["n_steps"], 3);
    EXPECT_DOUBLE_EQ(j["tau_u"].get<double>(), 0.08);
    EXPECT_DOUBLE_EQ(j["T_pred"].get<double>(), 0.8);
    EXPECT_EQ(j["problem_hash"], ProjectStore::hashText(problemText()));
    EXPECT_DOUBLE_EQ(j["certificate"]["eta"].get<double>(), 0.7);
    // What the setting runs on: solver, Hessian, bounds, the transcription, T and the clock.
    EXPECT_EQ(j["controller"]["solver"], "ipopt");
    EXPECT_EQ(j["controller"]["hessian"], "limited-memory");
    EXPECT_EQ(j["controller"]["u_min"], nlohmann::json::parse("[-50.0, -50.0]"));
    EXPECT_NE(j["controller"]["integration"].get<std::string>().find("n_steps = 3"), std::string::npos);
    EXPECT_EQ(j["controller"]["nominal_model"], true);
    EXPECT_EQ(j["conditions"]["clock"], "model");
    EXPECT_DOUBLE_EQ(j["conditions"]["T"].get<double>(), 0.5);
    // ... and it decodes back as the codec reads exported settings.
    EXPECT_EQ(codec::decode<ExportedSetting>(j).controller.uMax, (std::vector<double>{50, 50}));

    // The header compiles, and its values are what was exported.
    const std::string hdr = tmpDir() + "/setting.h", src = tmpDir() + "/use_setting.c";
    std::ofstream(hdr) << exportSettingHeader(ctx, cands[2]);
    std::ofstream(src) << "#include \"setting.h\"\n#include \"setting.h\"\n"
                          "_Static_assert(PVTOL_NMPC_KAPPA == 4, \"kappa\");\n"
                          "_Static_assert(PVTOL_NMPC_N_STEPS == 3, \"n_steps\");\n"
                          "_Static_assert(PVTOL_NMPC_NU == 2 && PVTOL_NMPC_NOMINAL_MODEL == 1, \"nu\");\n"
                          "static const double u_max[PVTOL_NMPC_NU] = PVTOL_NMPC_U_MAX;\n"
                          "int main(void) { return pvtol_nmpc_setting.n_pred == 10 && u_max[1] == 50 && "
                          "PVTOL_NMPC_SOLVER[0] == 'i' ? 0 : 1; }\n";
    EXPECT_EQ(run("cc -std=c11 -Wall -Werror -o " + tmpDir() + "/use_setting " + src), 0);
    EXPECT_EQ(run(tmpDir() + "/use_setting"), 0);

    const std::string csv = exportAdmissibleCsv(ctx, cands);
    std::istringstream is(csv);
    std::string line;
    std::getline(is, line);
    EXPECT_EQ(line.rfind("candidate,kappa,tau_u,n_steps,N_pred,T_pred,n_ctr,rho_f,rho_cstr,max_iter", 0), 0u);
    std::vector<std::string> rows;
    while (std::getline(is, line))
        rows.push_back(line);
    ASSERT_EQ(rows.size(), 2u); // the two admissible settings, best (lowest cost) first
    EXPECT_EQ(rows[0].substr(0, 2), "2,");
    EXPECT_EQ(rows[1].substr(0, 2), "0,");
}
