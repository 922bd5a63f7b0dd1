#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/cli/cli_common.hpp"
#include "core/common/error.hpp"
#include "core/pipeline/project_overview.hpp"
#include "core/store/project.hpp"
#ifdef DYNALABEL_HAS_QT_PLOT
#include "app/cli/iou_plot.hpp"
#endif

namespace dynalabel::cli {
namespace {

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) fail("cannot write " + path.string());
}

/// A file name from a sequence and a set: letters, digits, '-' and '_' only.
std::string plotName(const pipeline::OverviewRow& row) {
  std::string name = "iou_sequence" + std::to_string(row.sequence_id) + "_set" +
                     std::to_string(row.set_id) + ".png";
  return name;
}

}  // namespace

void addReportCommand(CLI::App& app) {
  struct Options {
    std::string project, out;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "A project's review: IoU, precision, recall and review progress per sequence and "
      "label set (Markdown, CSV, a PNG plot of IoU per scan)");
  cmd->add_option("--project", opt->project, "Project file (.dlproj)")->required();
  cmd->add_option("--out", opt->out,
                  "Folder for overview.md, overview.csv and one plot per evaluated set; without "
                  "it the Markdown table goes to stdout");
  cmd->add_flag("--json", opt->json, "Print JSON on stdout");
  cmd->callback([opt] {
    store::Project project(opt->project, store::Project::Mode::ReadOnly);
    const auto rows = pipeline::projectOverview(project);
    nlohmann::json files = nlohmann::json::array();
    if (!opt->out.empty()) {
      const std::filesystem::path out(opt->out);
      std::filesystem::create_directories(out);
      writeText(out / "overview.md", pipeline::overviewMarkdown(rows));
      writeText(out / "overview.csv", pipeline::overviewCsv(rows));
      files.push_back((out / "overview.md").string());
      files.push_back((out / "overview.csv").string());
#ifdef DYNALABEL_HAS_QT_PLOT
      for (const auto& row : rows) {
        if (row.iou_per_scan.empty()) continue;
        const auto path = out / plotName(row);
        writeIouPlot(path.string(), row.sequence + " · " + row.set_name, row.iou_per_scan);
        files.push_back(path.string());
      }
#else
      std::fprintf(stderr, "report: built without Qt, no plots\n");
#endif
    }
    if (opt->json) {
      nlohmann::json j = {{"rows", nlohmann::json::array()}, {"files", files}};
      for (const auto& r : rows)
        j["rows"].push_back(
            {{"sequence_id", r.sequence_id},
             {"sequence", r.sequence},
             {"set_id", r.set_id},
             {"set_name", r.set_name},
             {"kind", r.set_kind},
             {"truth_set_id", r.truth_set_id},
             {"mean_iou", r.mean_iou ? nlohmann::json(*r.mean_iou) : nlohmann::json()},
             {"pooled_iou", r.pooled_iou ? nlohmann::json(*r.pooled_iou) : nlohmann::json()},
             {"pooled_by_range", evaluation::toJson(r.pooled_by_range)},
             {"accepted", r.accepted},
             {"rejected", r.rejected},
             {"in_review", r.in_review},
             {"to_do", r.to_do},
             {"to_look_at", r.to_look_at}});
      printJson(j);
    } else if (opt->out.empty()) {
      std::fputs(pipeline::overviewMarkdown(rows).c_str(), stdout);
    } else {
      for (const auto& f : files) std::printf("wrote %s\n", f.get<std::string>().c_str());
    }
  });
}

}  // namespace dynalabel::cli
