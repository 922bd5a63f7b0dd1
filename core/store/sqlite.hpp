#pragma once
// A small RAII layer over the SQLite C API: connections, prepared statements, transactions.
// Every failure becomes a dynalabel::Error naming the database file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace dynalabel::store {

class Database {
 public:
  enum class Access { ReadWrite, ReadWriteCreate, ReadOnly };
  Database(const std::string& path, Access access);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;

  void exec(const std::string& sql);
  /// How long a write waits for another writer's lock before failing (default 10 s).
  void setBusyTimeout(int milliseconds);
  std::int64_t lastInsertId() const;
  int changes() const;
  const std::string& path() const { return path_; }
  bool readOnly() const { return access_ == Access::ReadOnly; }
  sqlite3* handle() const { return db_; }
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void failWithCode(int code, const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
  Access access_ = Access::ReadWrite;
  int busy_timeout_ms_ = 10000;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int index, std::int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<std::int64_t>(value)); }
  Statement& bind(int index, std::size_t value) {
    return bind(index, static_cast<std::int64_t>(value));
  }
  Statement& bind(int index, double value);
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, const char* value) { return bind(index, std::string(value)); }
  Statement& bindBlob(int index, const void* data, std::size_t size);
  Statement& bindNull(int index);
  Statement& bind(int index, const std::optional<std::int64_t>& value);

  /// Advances to the next row; false when done.
  bool step();
  /// Runs a statement that returns no rows.
  void run();
  void reset();

  std::int64_t int64(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  std::vector<std::uint8_t> blob(int column) const;
  bool isNull(int column) const;
  std::optional<std::int64_t> optionalInt64(int column) const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// BEGIN IMMEDIATE ... COMMIT; rolls back when destroyed without commit(). Immediate: the write
/// lock is taken up front, so two writers wait for each other instead of deadlocking.
class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace dynalabel::store
