#include "core/store/project.hpp"

#include <filesystem>

#include "core/common/error.hpp"
#include "core/io/trajectory_io.hpp"

namespace dynalabel::store {

std::int64_t Project::storeTrajectory(std::int64_t sequence_id, const std::string& name,
                                      const std::string& kind,
                                      std::optional<std::int64_t> label_set,
                                      const Trajectory& trajectory,
                                      const std::string& params_json) {
  Transaction t(db_);
  Statement q(db_,
              "INSERT INTO trajectories(sequence_id, name, kind, label_set_id, params, tum) VALUES "
              "(?,?,?,?,?,?)");
  q.bind(1, sequence_id).bind(2, name).bind(3, kind).bind(4, label_set);
  q.bind(5, params_json.empty() ? std::string("{}") : params_json)
      .bind(6, io::formatTumTrajectory(trajectory))
      .run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

std::vector<TrajectoryRecord> Project::trajectories(std::int64_t sequence_id) {
  std::vector<TrajectoryRecord> out;
  Statement q(
      db_,
      "SELECT id, sequence_id, name, kind, params, created_at, label_set_id FROM trajectories "
      "WHERE sequence_id = ? ORDER BY id");
  q.bind(1, sequence_id);
  while (q.step())
    out.push_back(
        {q.int64(0), q.int64(1), q.text(2), q.text(3), q.text(4), q.text(5), q.optionalInt64(6)});
  return out;
}

Trajectory Project::loadTrajectory(std::int64_t id) {
  Statement q(db_, "SELECT tum FROM trajectories WHERE id = ?");
  q.bind(1, id);
  if (!q.step()) failInFile(path(), "no trajectory " + std::to_string(id));
  return io::parseTumTrajectory(q.text(0), path() + " (trajectory " + std::to_string(id) + ")");
}

std::int64_t Project::createJob(const std::string& kind, const std::string& params_json) {
  Transaction t(db_);
  Statement q(db_, "INSERT INTO jobs(kind, state, params) VALUES (?, 'queued', ?)");
  q.bind(1, kind).bind(2, params_json.empty() ? std::string("{}") : params_json).run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

void Project::updateJob(std::int64_t id, const std::string& state, double progress,
                        const std::string& message, const std::string& error,
                        const std::string& result_json) {
  Transaction t(db_);
  Statement q(db_,
              "UPDATE jobs SET state = ?, progress = ?, message = ?, error = ?, result = ?, "
              "updated_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?");
  q.bind(1, state).bind(2, progress).bind(3, message).bind(4, error);
  q.bind(5, result_json.empty() ? std::string("{}") : result_json).bind(6, id).run();
  t.commit();
}

JobRecord Project::job(std::int64_t id) {
  for (auto& j : jobs())
    if (j.id == id) return j;
  failInFile(path(), "no job " + std::to_string(id));
}

std::vector<JobRecord> Project::jobs() {
  std::vector<JobRecord> out;
  Statement q(
      db_,
      "SELECT id, kind, state, message, error, params, result, progress FROM jobs ORDER BY id");
  while (q.step())
    out.push_back(
        {q.int64(0), q.text(1), q.text(2), q.text(3), q.text(4), q.text(5), q.text(6), q.real(7)});
  return out;
}

std::int64_t Project::registerModel(const std::string& model_path, const std::string& variant,
                                    const std::string& metadata_json) {
  Transaction t(db_);
  Statement q(db_, "INSERT INTO models(path, variant, metadata) VALUES (?,?,?)");
  q.bind(1, std::filesystem::absolute(model_path).lexically_normal().string())
      .bind(2, variant)
      .bind(3, metadata_json)
      .run();
  const std::int64_t id = db_.lastInsertId();
  t.commit();
  return id;
}

}  // namespace dynalabel::store
