// The store's schema as an ordered list of migrations. Migration i (1-based) takes the database
// from schema version i - 1 to i; ApplyMigrations runs the missing ones, each in its own write
// transaction together with the update of the `schema_version` row, and refuses a database whose
// version is newer than the newest migration this code knows (FailedPrecondition naming both).
#ifndef TRAJBENCH_SERVER_STORE_STORE_SCHEMA_H_
#define TRAJBENCH_SERVER_STORE_STORE_SCHEMA_H_

#include "absl/status/statusor.h"
#include "server/store/sqlite_db.h"

namespace trajbench::store {

// The newest schema version this code knows.
int LatestSchemaVersion();

// The version the database is at afterwards (LatestSchemaVersion()).
absl::StatusOr<int> ApplyMigrations(SqliteDb& db);

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_STORE_SCHEMA_H_
