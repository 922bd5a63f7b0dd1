#include "core/store/sqlite.hpp"

#include <sqlite3.h>

#include "core/common/error.hpp"

namespace dynalabel::store {
Database::Database(const std::string& path, Access access) : path_(path), access_(access) {
  int flags = SQLITE_OPEN_NOMUTEX;
  if (access == Access::ReadOnly)
    flags |= SQLITE_OPEN_READONLY;
  else if (access == Access::ReadWrite)
    flags |= SQLITE_OPEN_READWRITE;
  else
    flags |= SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    if (db_) sqlite3_close(db_);
    db_ = nullptr;
    failInFile(path, "cannot open project: " + msg);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms_);
}

void Database::setBusyTimeout(int milliseconds) {
  busy_timeout_ms_ = milliseconds;
  sqlite3_busy_timeout(db_, milliseconds);
}

Database::~Database() {
  if (db_) sqlite3_close_v2(db_);
}

Database::Database(Database&& other) noexcept
    : db_(other.db_),
      path_(std::move(other.path_)),
      access_(other.access_),
      busy_timeout_ms_(other.busy_timeout_ms_) {
  other.db_ = nullptr;
}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    if (db_) sqlite3_close_v2(db_);
    db_ = other.db_;
    path_ = std::move(other.path_);
    access_ = other.access_;
    busy_timeout_ms_ = other.busy_timeout_ms_;
    other.db_ = nullptr;
  }
  return *this;
}

void Database::fail(const std::string& what) const {
  failWithCode(sqlite3_extended_errcode(db_), what);
}

void Database::failWithCode(int code, const std::string& what) const {
  const int primary = code & 0xFF;
  // What is wrong with the file is all a user needs; which statement met it is not.
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED)
    failInFile(path_, "the project is locked by another program (waited " +
                          std::to_string(busy_timeout_ms_) + " ms)");
  if (primary == SQLITE_READONLY) failInFile(path_, "the project file is read-only");
  if (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB)
    failInFile(path_, std::string("the project file is damaged or not a dynalabel project (") +
                          sqlite3_errmsg(db_) + ")");
  if (primary == SQLITE_FULL) failInFile(path_, "the disk is full");
  failInFile(path_, what + ": " + sqlite3_errmsg(db_));
}

void Database::exec(const std::string& sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (message) sqlite3_free(message);
  if (rc != SQLITE_OK) failWithCode(rc, "SQL failed");
}

std::int64_t Database::lastInsertId() const {
  return sqlite3_last_insert_rowid(db_);
}
int Database::changes() const {
  return sqlite3_changes(db_);
}

Statement::Statement(Database& db, const std::string& sql) : db_(db) {
  const int rc = sqlite3_prepare_v2(db.handle(), sql.c_str(), -1, &stmt_, nullptr);
  if (rc != SQLITE_OK) db_.failWithCode(rc, "cannot prepare query");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::bind(int i, std::int64_t v) {
  if (sqlite3_bind_int64(stmt_, i, v) != SQLITE_OK) db_.fail("bind failed");
  return *this;
}
Statement& Statement::bind(int i, double v) {
  if (sqlite3_bind_double(stmt_, i, v) != SQLITE_OK) db_.fail("bind failed");
  return *this;
}
Statement& Statement::bind(int i, const std::string& v) {
  if (sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT) !=
      SQLITE_OK)
    db_.fail("bind failed");
  return *this;
}
Statement& Statement::bindBlob(int i, const void* data, std::size_t size) {
  if (sqlite3_bind_blob64(stmt_, i, data, size, SQLITE_TRANSIENT) != SQLITE_OK)
    db_.fail("bind failed");
  return *this;
}
Statement& Statement::bindNull(int i) {
  if (sqlite3_bind_null(stmt_, i) != SQLITE_OK) db_.fail("bind failed");
  return *this;
}
Statement& Statement::bind(int i, const std::optional<std::int64_t>& v) {
  return v ? bind(i, *v) : bindNull(i);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_.failWithCode(rc, "query failed");
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::int64_t Statement::int64(int c) const {
  return sqlite3_column_int64(stmt_, c);
}
double Statement::real(int c) const {
  return sqlite3_column_double(stmt_, c);
}
std::string Statement::text(int c) const {
  const auto* p = sqlite3_column_text(stmt_, c);
  return p ? std::string(reinterpret_cast<const char*>(p),
                         static_cast<std::size_t>(sqlite3_column_bytes(stmt_, c)))
           : std::string();
}
std::vector<std::uint8_t> Statement::blob(int c) const {
  const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt_, c));
  const int n = sqlite3_column_bytes(stmt_, c);
  return p ? std::vector<std::uint8_t>(p, p + n) : std::vector<std::uint8_t>();
}
bool Statement::isNull(int c) const {
  return sqlite3_column_type(stmt_, c) == SQLITE_NULL;
}
std::optional<std::int64_t> Statement::optionalInt64(int c) const {
  if (isNull(c)) return std::nullopt;
  return int64(c);
}

Transaction::Transaction(Database& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace dynalabel::store
