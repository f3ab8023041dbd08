#include "store/Schema.h"

#include "store/Sqlite.h"

namespace mpct::schema {

namespace {

const char* kVersion1 = R"sql(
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

const char* kVersion2 = R"sql(
CREATE TABLE trajectories (
  study_id INTEGER NOT NULL REFERENCES studies(id), candidate INTEGER NOT NULL,
  batch INTEGER NOT NULL, scenario INTEGER NOT NULL, data TEXT NOT NULL,
  PRIMARY KEY (study_id, candidate, batch, scenario));
)sql";

void stamp(sqlite3* db, const std::string& where)
{
    sql::exec(db, "PRAGMA application_id = " + std::to_string(kApplicationId), where);
    sql::exec(db, "PRAGMA user_version = " + std::to_string(kVersion), where);
}

} // namespace

void create(sqlite3* db, const std::string& where)
{
    sql::Transaction t(db, where);
    sql::exec(db, kVersion1, where);
    sql::exec(db, kVersion2, where);
    stamp(db, where);
    t.commit();
}

void migrate(sqlite3* db, int from, const std::string& where)
{
    sql::Transaction t(db, where); // all or nothing
    if (from < 2)
        sql::exec(db, kVersion2, where);
    stamp(db, where);
    t.commit();
}

std::vector<std::string> columns(const std::string& table)
{
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(":memory:", &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_MEMORY, nullptr) != SQLITE_OK) {
        sqlite3_close(db);
        throw std::runtime_error("schema: cannot open an in-memory database");
    }
    std::vector<std::string> out;
    try {
        create(db, "schema");
        sql::Stmt q(db, "SELECT name FROM pragma_table_info(?)", "schema");
        q.bind(1, table);
        while (q.step())
            out.push_back(q.text(0));
    } catch (...) {
        sqlite3_close(db);
        throw;
    }
    sqlite3_close(db);
    return out;
}

std::vector<std::string> tables(int version)
{
    std::vector<std::string> t{"problems", "studies", "scenarios", "evaluations", "exclusions", "candidates"};
    if (version >= 2)
        t.push_back("trajectories");
    return t;
}

} // namespace mpct::schema
