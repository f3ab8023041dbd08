#pragma once
/// \file Schema.h
/// The project file's tables, and how an older file is brought up to date. Version 1 was the
/// first release; version 2 added `trajectories`; version 3 changed no table, but its payloads
/// hold the long run's fields (a study's horizon, an outcome's settling), which an older reader
/// would refuse as unknown keys: it is told the file is newer instead.

#include <sqlite3.h>

#include <string>
#include <vector>

namespace mpct::schema {

constexpr int kVersion = 3;
constexpr int kApplicationId = 0x4D504354; // "MPCT"

/// Creates the tables and writes the application id and the schema version, all in one
/// transaction: a file is either a complete empty project or not one at all.
void create(sqlite3* db, const std::string& where);
/// Upgrades a file of version `from` < kVersion, in one transaction.
void migrate(sqlite3* db, int from, const std::string& where);
/// The tables a file of `version` has.
std::vector<std::string> tables(int version);
/// The columns of `table` as this version creates it, in order: read from the schema's own SQL
/// (an in-memory database made by create()), so that the check cannot drift from it.
std::vector<std::string> columns(const std::string& table);

} // namespace mpct::schema
