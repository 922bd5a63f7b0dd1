#pragma once
// The project's schema, versioned with PRAGMA user_version and migrated forward in place.
#include <string>

namespace dynalabel::store {

class Database;

inline constexpr int kSchemaVersion = 4;

/// The schema of version 1 (kept so tests can build an old project and migrate it).
const char* schemaVersion1();

/// Brings a database to kSchemaVersion inside one transaction: creates a fresh one, or migrates
/// an older one step by step. Throws Error for a project written by a newer dynalabel.
void migrate(Database& db);

int schemaVersionOf(Database& db);

}  // namespace dynalabel::store
