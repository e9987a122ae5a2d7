#include "experiments/sqlite_handle.h"

#include <stdexcept>

namespace bboe {

SqliteConnection::SqliteConnection(const std::string& path, int flags) : path_(path) {
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &raw, flags, nullptr);
  db_.reset(raw);  // sqlite3_open_v2 hands out a handle even on failure; it must be closed
  if (rc != SQLITE_OK) fail("cannot open");
  // A concurrent reader (the report, a second sweep being refused) waits instead of failing.
  sqlite3_busy_timeout(db_.get(), 10000);
}

void SqliteConnection::fail(const std::string& what) const {
  throw std::runtime_error(path_ + ": " + what + ": " + (db_ ? sqlite3_errmsg(db_.get()) : "out of memory"));
}

void SqliteConnection::execute(const std::string& sql) {
  char* message = nullptr;
  if (sqlite3_exec(db_.get(), sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw std::runtime_error(path_ + ": " + text + " in: " + sql.substr(0, 80));
  }
}

SqliteStatement SqliteConnection::prepare(const std::string& sql) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_.get(), sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) fail("cannot prepare '" + sql.substr(0, 80) + "'");
  return SqliteStatement(*this, statement);
}

void SqliteStatement::check(int rc) {
  if (rc != SQLITE_OK) connection_->fail("bind failed");
}

SqliteStatement& SqliteStatement::bind(int index, std::int64_t value) {
  check(sqlite3_bind_int64(stmt_.get(), index, value));
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, double value) {
  check(sqlite3_bind_double(stmt_.get(), index, value));
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, const std::string& value) {
  check(sqlite3_bind_text(stmt_.get(), index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT));
  return *this;
}

SqliteStatement& SqliteStatement::bind(int index, std::optional<double> value) {
  if (value) return bind(index, *value);
  check(sqlite3_bind_null(stmt_.get(), index));
  return *this;
}

bool SqliteStatement::step() {
  const int rc = sqlite3_step(stmt_.get());
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  connection_->fail("step failed");
}

void SqliteStatement::run() {
  while (step()) {
  }
  sqlite3_reset(stmt_.get());
  sqlite3_clear_bindings(stmt_.get());
}

std::string SqliteStatement::text(int column) const {
  const unsigned char* value = sqlite3_column_text(stmt_.get(), column);
  return value ? reinterpret_cast<const char*>(value) : "";
}

SqliteTransaction::SqliteTransaction(SqliteConnection& connection) : connection_(connection) { connection_.execute("BEGIN IMMEDIATE"); }

SqliteTransaction::~SqliteTransaction() {
  if (!committed_) {
    try {
      connection_.execute("ROLLBACK");
    } catch (const std::exception&) {
      // Nothing more can be done in a destructor; SQLite rolls back on close anyway.
    }
  }
}

void SqliteTransaction::commit() {
  connection_.execute("COMMIT");
  committed_ = true;
}

}  // namespace bboe
