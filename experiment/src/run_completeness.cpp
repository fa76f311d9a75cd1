#include "granary/experiment/run_completeness.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "granary/core/cloud_file.hpp"
#include "granary/core/file_name.hpp"
#include "granary/core/png_image.hpp"

namespace granary::experiment {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// "" when FILE parses as its extension says; the file types granary's runs write.
std::string parse_problem(const fs::path& file) {
  const std::string ext = core::lower_extension(file.string());
  try {
    if (ext == ".json") {
      if (nlohmann::json::parse(bytes_of(file), nullptr, false).is_discarded()) return "is not valid JSON";
    } else if (ext == ".yaml") {
      if (!YAML::LoadFile(file.string()).IsMap()) return "is not a YAML map";
    } else if (ext == ".pcd") {
      core::read_scan_pcd(file.string());
    } else if (ext == ".ply") {
      core::load_cloud(file.string());
    } else if (ext == ".png") {
      if (!core::is_whole_png(file.string())) return "is not a whole PNG image";
    } else if (fs::file_size(file) == 0) {
      return "is empty";
    }
  } catch (const std::exception&) {
    return "does not parse as " + ext.substr(ext.empty() ? 0 : 1);
  }
  return "";
}

}  // namespace

std::string incomplete_run_problem(const std::string& target) {
  const fs::path p(target);
  const bool dir = fs::is_directory(p);
  const fs::path report = dir ? p / "report.json" : p;
  if (!fs::is_regular_file(report)) return report.string() + ": missing: the run did not complete";
  const auto j = nlohmann::json::parse(bytes_of(report), nullptr, false);
  if (j.is_discarded()) return report.string() + ": is not valid JSON: the run did not complete";
  if (!j.is_object() || j.value("complete", false) != true)
    return report.string() + ": has no \"complete\": true: the run did not complete";
  if (!dir) return "";
  for (const auto& entry : fs::recursive_directory_iterator(p)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name.rfind(".", 0) == 0) continue;  // another process's temporary file, not yet an output
    const std::string problem = parse_problem(entry.path());
    if (!problem.empty()) return entry.path().string() + ": " + problem;
  }
  return "";
}

}  // namespace granary::experiment
