#pragma once
/// \file Sqlite.h
/// The two SQLite helpers the store needs: a prepared statement finalised on scope exit, and a
/// transaction rolled back unless committed. Errors are StoreErrors prefixed with `where`
/// (the file).

#include "store/StoreError.h"

#include <sqlite3.h>

#include <string>

namespace mpct::sql {

class Stmt {
public:
    Stmt(sqlite3* db, const std::string& sql, const std::string& where);
    ~Stmt() { sqlite3_finalize(m_s); }
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;
    Stmt& bind(int i, long v);
    Stmt& bind(int i, int v) { return bind(i, static_cast<long>(v)); }
    Stmt& bind(int i, double v);
    Stmt& bind(int i, const std::string& v);
    /// True while there is a row.
    bool step();
    /// Ready to run again with new bindings (a statement kept across many rows).
    void reset()
    {
        sqlite3_reset(m_s);
        sqlite3_clear_bindings(m_s);
    }
    long integer(int c) const { return sqlite3_column_int64(m_s, c); }
    double real(int c) const { return sqlite3_column_double(m_s, c); }
    std::string text(int c) const;

private:
    sqlite3* m_db;
    sqlite3_stmt* m_s = nullptr;
    std::string m_where;
};

/// BEGIN IMMEDIATE ... COMMIT, rolled back if an exception leaves the scope.
class Transaction {
public:
    Transaction(sqlite3* db, const std::string& where);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void commit();

private:
    sqlite3* m_db;
    std::string m_where;
    bool m_done = false;
};

/// Runs `sql` (several statements allowed).
void exec(sqlite3* db, const std::string& sql, const std::string& where);

} // namespace mpct::sql
