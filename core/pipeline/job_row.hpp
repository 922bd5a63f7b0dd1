#pragma once
// How a user action that failed or was cancelled ends its row in the project's jobs table.
#include <cstdint>
#include <exception>

#include "core/common/error.hpp"
#include "core/store/project.hpp"

namespace dynalabel::pipeline {

/// Marks the job "cancelled" or "failed", with what stopped it.
inline void endJobWith(store::Project& project, std::int64_t job, const std::exception& e) {
  project.updateJob(job, dynamic_cast<const Cancelled*>(&e) ? "cancelled" : "failed", 0.0, "",
                    e.what());
}

}  // namespace dynalabel::pipeline
