#pragma once
// A thin RAII layer over the SQLite3 C API: a connection, prepared statements with typed binds,
// and a transaction guard that rolls back unless committed. Errors throw std::runtime_error
// naming the database and SQLite's message.

#include <sqlite3.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace bboe {

class SqliteStatement;

class SqliteConnection {
 public:
  SqliteConnection(const std::string& path, int flags);
  void execute(const std::string& sql);
  SqliteStatement prepare(const std::string& sql);
  std::int64_t lastInsertId() const { return sqlite3_last_insert_rowid(db_.get()); }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Closer {
    void operator()(sqlite3* db) const { sqlite3_close(db); }
  };
  std::string path_;
  std::unique_ptr<sqlite3, Closer> db_;
};

class SqliteStatement {
 public:
  SqliteStatement(const SqliteConnection& connection, sqlite3_stmt* statement) : connection_(&connection), stmt_(statement) {}

  // Binds are 1-based, as in SQLite; nullopt binds NULL.
  SqliteStatement& bind(int index, std::int64_t value);
  SqliteStatement& bind(int index, double value);
  SqliteStatement& bind(int index, const std::string& value);
  SqliteStatement& bind(int index, std::optional<double> value);
  // Steps once; true while a row is available.
  bool step();
  // Runs a statement that returns no rows, then resets it for reuse.
  void run();

  std::int64_t integer(int column) const { return sqlite3_column_int64(stmt_.get(), column); }
  double real(int column) const { return sqlite3_column_double(stmt_.get(), column); }
  bool isNull(int column) const { return sqlite3_column_type(stmt_.get(), column) == SQLITE_NULL; }
  std::string text(int column) const;
  int columnCount() const { return sqlite3_column_count(stmt_.get()); }
  std::string columnName(int column) const { return sqlite3_column_name(stmt_.get(), column); }

 private:
  struct Finalizer {
    void operator()(sqlite3_stmt* s) const { sqlite3_finalize(s); }
  };
  void check(int rc);
  const SqliteConnection* connection_;
  std::unique_ptr<sqlite3_stmt, Finalizer> stmt_;
};

// BEGIN IMMEDIATE on construction; ROLLBACK on destruction unless commit() ran.
class SqliteTransaction {
 public:
  explicit SqliteTransaction(SqliteConnection& connection);
  ~SqliteTransaction();
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;
  void commit();

 private:
  SqliteConnection& connection_;
  bool committed_ = false;
};

}  // namespace bboe
