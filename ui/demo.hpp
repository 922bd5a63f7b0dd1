#pragma once
// The built-in demo: a short simulated crowd sequence imported into a fresh project, so a new
// user sees the whole loop (labeler in the background, review, edits) at once.
#include <QString>

#include "core/jobs/job.hpp"

namespace dynalabel::ui {

inline constexpr int kDemoScans = 40;

/// Default place of the demo (the user's application data folder).
QString defaultDemoFolder();
/// Simulates the sequence and creates the project in `folder`; returns the project path.
QString createDemoProject(const QString& folder, const jobs::JobContext& context = {});

}  // namespace dynalabel::ui
