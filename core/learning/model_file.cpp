#include "core/learning/model_file.hpp"

#include <cmath>
#include <filesystem>

#include <malloc.h>

#include "core/common/error.hpp"

namespace dynalabel::learning {

void saveModel(const std::string& path, MiniNet3D& net, const ModelInfo& info) {
  torch::serialize::OutputArchive archive;
  net->save(archive);
  nlohmann::json meta = {{"format", "dynalabel-3d-mininet"},
                         {"version", 1},
                         {"variant", toString(info.variant)},
                         {"rows", info.rows},
                         {"columns", info.columns},
                         {"normalization", info.normalization.toJson()},
                         {"intensity", toString(info.intensity)},
                         {"residual_offsets", info.residual_offsets},
                         {"residual_form", toString(info.residual_form)},
                         {"class_weights", info.class_weights},
                         {"moving_threshold", info.moving_threshold},
                         {"training", info.training}};
  if (info.flip_average_threshold) meta["flip_average_threshold"] = *info.flip_average_threshold;
  archive.write("dynalabel_metadata", c10::IValue(meta.dump()));
  const std::string tmp = path + ".tmp";
  archive.save_to(tmp);
  std::filesystem::rename(tmp, path);
}

MiniNet3D loadModel(const std::string& path, ModelInfo& info) {
  if (!std::filesystem::exists(path)) failInFile(path, "no such model file");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const std::exception&) {
    failInFile(path, "not a model file (cannot be read as a torch archive)");
  }
  c10::IValue meta_value;
  std::string intensity = "raw";
  if (!archive.try_read("dynalabel_metadata", meta_value) || !meta_value.isString())
    failInFile(path, "not a dynalabel 3D-MiniNet model (no metadata)");
  try {
    const auto meta = nlohmann::json::parse(meta_value.toStringRef());
    if (meta.value("format", "") != "dynalabel-3d-mininet")
      failInFile(path, "not a dynalabel 3D-MiniNet model");
    info.variant = parseVariant(meta.at("variant").get<std::string>());
    info.rows = meta.at("rows").get<int>();
    info.columns = meta.at("columns").get<int>();
    try {
      info.normalization = Normalization::fromJson(meta.at("normalization"));
    } catch (const Error& e) {
      failInFile(path, std::string("damaged model metadata: ") + e.what());
    }
    intensity = meta.value("intensity", intensity);  // files before encodings: raw
    info.residual_offsets = meta.value("residual_offsets", std::vector<int>());
    try {
      checkResidualOffsets(info.residual_offsets);
      info.residual_form = parseResidualForm(meta.value("residual_form", "pixel"));
    } catch (const Error& e) {
      failInFile(path, std::string("damaged model metadata: ") + e.what());
    }
    if (info.normalization.channels() != info.inputChannels())
      failInFile(path, "damaged model metadata: the normalization has " +
                           std::to_string(info.normalization.channels()) + " channels, the model " +
                           std::to_string(info.inputChannels()));
    info.training = meta.value("training", nlohmann::json::object());
    info.class_weights = meta.value("class_weights", std::array<float, 2>{1.0f, 1.0f});
    if (!(info.class_weights[0] > 0.0f) || !(info.class_weights[1] > 0.0f))
      failInFile(path, "damaged model metadata: class weights must be positive");
    info.moving_threshold = meta.value("moving_threshold", 0.5f);
    if (!(info.moving_threshold > 0.0f && info.moving_threshold < 1.0f))
      failInFile(path, "damaged model metadata: the moving threshold must lie between 0 and 1");
    info.flip_average_threshold.reset();
    if (meta.contains("flip_average_threshold")) {
      info.flip_average_threshold = meta.at("flip_average_threshold").get<float>();
      if (!(*info.flip_average_threshold > 0.0f && *info.flip_average_threshold < 1.0f))
        failInFile(path,
                   "damaged model metadata: the mirror average's threshold must lie between 0 and "
                   "1");
    }
  } catch (const nlohmann::json::exception& e) {
    failInFile(path, std::string("damaged model metadata: ") + e.what());
  }
  try {
    info.intensity = parseIntensityEncoding(intensity);
  } catch (const Error& e) {
    failInFile(path, std::string("damaged model metadata: ") + e.what());
  }
  MiniNet3D net(info.variant, info.inputChannels());
  try {
    net->load(archive);
  } catch (const std::exception& e) {
    failInFile(path, "the weights do not fit a '" + toString(info.variant) + "' 3D-MiniNet (" +
                         std::string(e.what()).substr(0, 120) + ")");
  }
  return net;
}

torch::Tensor calibratedLogits(const torch::Tensor& logits, const std::array<float, 2>& weights) {
  const torch::Tensor log_weights =
      torch::tensor({std::log(weights[0]), std::log(weights[1])}).view({1, 2, 1, 1});
  return logits - log_weights.to(logits.dtype());
}

void tuneAllocatorForTensors() {
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
    return true;
  }();
  (void)done;
}

}  // namespace dynalabel::learning
