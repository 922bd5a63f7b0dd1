#include "core/store/schema.hpp"

#include "core/common/error.hpp"
#include "core/store/sqlite.hpp"

namespace dynalabel::store {
namespace {

constexpr const char* kVersion1 = R"sql(
CREATE TABLE sequences (
  id INTEGER PRIMARY KEY,
  path TEXT NOT NULL UNIQUE,
  checksum TEXT NOT NULL,
  format TEXT NOT NULL,
  sensor TEXT NOT NULL,
  location TEXT NOT NULL DEFAULT '',
  scan_count INTEGER NOT NULL,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE scans (
  sequence_id INTEGER NOT NULL REFERENCES sequences(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  stamp_ns INTEGER NOT NULL,
  points INTEGER,
  PRIMARY KEY (sequence_id, idx)
);
CREATE TABLE label_sets (
  id INTEGER PRIMARY KEY,
  sequence_id INTEGER NOT NULL REFERENCES sequences(id) ON DELETE CASCADE,
  kind TEXT NOT NULL CHECK (kind IN ('ground_truth', 'auto', 'model', 'manual')),
  name TEXT NOT NULL,
  parent_id INTEGER REFERENCES label_sets(id),
  author TEXT NOT NULL DEFAULT '',
  params TEXT NOT NULL DEFAULT '{}',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE labels (
  set_id INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  scan INTEGER NOT NULL,
  revision INTEGER NOT NULL DEFAULT 1,
  points INTEGER NOT NULL,
  data BLOB NOT NULL,
  PRIMARY KEY (set_id, scan)
);
CREATE TABLE edits (
  id INTEGER PRIMARY KEY,
  set_id INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  scan INTEGER NOT NULL,
  author TEXT NOT NULL,
  time TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  description TEXT NOT NULL DEFAULT '',
  points INTEGER NOT NULL,
  changes BLOB NOT NULL,
  undone INTEGER NOT NULL DEFAULT 0
);
CREATE INDEX edits_by_set ON edits(set_id, id);
CREATE TABLE reviews (
  sequence_id INTEGER NOT NULL REFERENCES sequences(id) ON DELETE CASCADE,
  scan INTEGER NOT NULL,
  status TEXT NOT NULL CHECK (status IN ('todo', 'in_review', 'accepted', 'rejected')),
  reviewer TEXT NOT NULL DEFAULT '',
  comment TEXT NOT NULL DEFAULT '',
  time TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  PRIMARY KEY (sequence_id, scan)
);
CREATE TABLE metrics (
  id INTEGER PRIMARY KEY,
  pred_set INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  truth_set INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  scan INTEGER,
  iou REAL NOT NULL, precision REAL NOT NULL, recall REAL NOT NULL,
  tp INTEGER NOT NULL, fp INTEGER NOT NULL, fn INTEGER NOT NULL,
  protocol TEXT NOT NULL DEFAULT '{}',
  time TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE INDEX metrics_by_pair ON metrics(pred_set, truth_set, scan);
)sql";

// Version 2 records trajectories, background jobs, trained models (and which model made a
// label set) and the labeler's per-point diagnostics (candidate, ground, cluster flags).
constexpr const char* kMigrate1To2 = R"sql(
ALTER TABLE label_sets ADD COLUMN model_id INTEGER;
CREATE TABLE trajectories (
  id INTEGER PRIMARY KEY,
  sequence_id INTEGER NOT NULL REFERENCES sequences(id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  kind TEXT NOT NULL,
  label_set_id INTEGER REFERENCES label_sets(id) ON DELETE SET NULL,
  params TEXT NOT NULL DEFAULT '{}',
  tum TEXT NOT NULL,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE jobs (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL,
  state TEXT NOT NULL CHECK (state IN ('queued', 'running', 'done', 'failed', 'cancelled')),
  progress REAL NOT NULL DEFAULT 0,
  message TEXT NOT NULL DEFAULT '',
  error TEXT NOT NULL DEFAULT '',
  params TEXT NOT NULL DEFAULT '{}',
  result TEXT NOT NULL DEFAULT '{}',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  updated_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE label_flags (
  set_id INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  scan INTEGER NOT NULL,
  data BLOB NOT NULL,
  PRIMARY KEY (set_id, scan)
);
CREATE TABLE models (
  id INTEGER PRIMARY KEY,
  path TEXT NOT NULL,
  variant TEXT NOT NULL,
  metadata TEXT NOT NULL DEFAULT '{}',
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
)sql";

// Version 3 keeps the labeller's object tracks with its label sets: each track's steps (JSON, as
// in tracks.json) and, per scan, which track each point belongs to; and an edit of several scans
// (along a track, in the aggregated view) is one step: its rows share a group (NULL: alone).
constexpr const char* kMigrate2To3 = R"sql(
ALTER TABLE edits ADD COLUMN group_id INTEGER;
CREATE TABLE tracks (
  set_id INTEGER PRIMARY KEY REFERENCES label_sets(id) ON DELETE CASCADE,
  data TEXT NOT NULL
);
CREATE TABLE track_points (
  set_id INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  scan INTEGER NOT NULL,
  data BLOB NOT NULL,
  PRIMARY KEY (set_id, scan)
);
)sql";

// Version 4 keeps the metrics' counts by distance from the sensor (the evaluation's range bands)
// for every scan, so the review shows where an evaluated set misses without evaluating again.
constexpr const char* kMigrate3To4 = R"sql(
CREATE TABLE metric_bands (
  pred_set INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  truth_set INTEGER NOT NULL REFERENCES label_sets(id) ON DELETE CASCADE,
  scan INTEGER NOT NULL,
  from_m REAL NOT NULL, to_m REAL NOT NULL,
  tp INTEGER NOT NULL, fp INTEGER NOT NULL, fn INTEGER NOT NULL, tn INTEGER NOT NULL,
  PRIMARY KEY (pred_set, truth_set, scan, from_m)
);
)sql";

}  // namespace

const char* schemaVersion1() {
  return kVersion1;
}

int schemaVersionOf(Database& db) {
  Statement q(db, "PRAGMA user_version");
  return q.step() ? static_cast<int>(q.int64(0)) : 0;
}

void migrate(Database& db) {
  int version = schemaVersionOf(db);
  if (version > kSchemaVersion)
    failInFile(db.path(), "this project was written by a newer dynalabel (schema " +
                              std::to_string(version) + "; this version reads up to " +
                              std::to_string(kSchemaVersion) + ")");
  if (version == kSchemaVersion) return;
  if (db.readOnly())
    failInFile(db.path(), "the project has schema " + std::to_string(version) +
                              " and needs an upgrade, but it is read-only");
  Transaction t(db);
  if (version == 0) {
    // A fresh file, or something that is not a project at all.
    Statement tables(db, "SELECT count(*) FROM sqlite_master");
    if (tables.step() && tables.int64(0) > 0)
      failInFile(db.path(), "not a dynalabel project (unknown tables)");
    db.exec(kVersion1);
    version = 1;
  }
  if (version == 1) {
    db.exec(kMigrate1To2);
    version = 2;
  }
  if (version == 2) {
    db.exec(kMigrate2To3);
    version = 3;
  }
  if (version == 3) {
    db.exec(kMigrate3To4);
    version = 4;
  }
  db.exec("PRAGMA user_version = " + std::to_string(version));
  t.commit();
}

}  // namespace dynalabel::store
