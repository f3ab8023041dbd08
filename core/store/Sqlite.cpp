#include "store/Sqlite.h"

namespace mpct::sql {

Stmt::Stmt(sqlite3* db, const std::string& sql, const std::string& where) : m_db(db), m_where(where)
{
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &m_s, nullptr) != SQLITE_OK)
        throw StoreError(m_where + ": " + sqlite3_errmsg(db) + " in: " + sql);
}

Stmt& Stmt::bind(int i, long v)
{
    sqlite3_bind_int64(m_s, i, v);
    return *this;
}

Stmt& Stmt::bind(int i, double v)
{
    sqlite3_bind_double(m_s, i, v);
    return *this;
}

Stmt& Stmt::bind(int i, const std::string& v)
{
    sqlite3_bind_text(m_s, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
}

bool Stmt::step()
{
    const int rc = sqlite3_step(m_s);
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE)
        return false;
    throw StoreError(m_where + ": " + sqlite3_errmsg(m_db));
}

std::string Stmt::text(int c) const
{
    const unsigned char* t = sqlite3_column_text(m_s, c);
    return t ? std::string(reinterpret_cast<const char*>(t), static_cast<size_t>(sqlite3_column_bytes(m_s, c)))
             : std::string();
}

void exec(sqlite3* db, const std::string& sql, const std::string& where)
{
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        const std::string m = err ? err : "error";
        sqlite3_free(err);
        throw StoreError(where + ": " + m);
    }
}

Transaction::Transaction(sqlite3* db, const std::string& where) : m_db(db), m_where(where)
{
    exec(db, "BEGIN IMMEDIATE", where);
}

Transaction::~Transaction()
{
    if (!m_done)
        sqlite3_exec(m_db, "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit()
{
    exec(m_db, "COMMIT", m_where);
    m_done = true;
}

} // namespace mpct::sql
