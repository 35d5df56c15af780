#include "scenarios/cli/setup_commands.hpp"

#include <nlohmann/json.hpp>

#include "scenarios/run/run_support.hpp"

namespace raildyn::cli {

std::filesystem::path result_file_path(const std::string& output, const std::string& file) {
  const std::filesystem::path name = std::filesystem::path(file).stem().string() + ".h5";
  if (output.empty()) return name;
  if (output.back() == '/' || std::filesystem::is_directory(output)) return std::filesystem::path(output) / name;
  return output;
}

std::filesystem::path output_path(const SetupOptions& options) { return result_file_path(options.output, options.file); }

void add_setup_fields(nlohmann::json& report, const SetupOptions& options, const std::string& kind,
                      const std::optional<std::string>& failure) {
  report["raildyn_version"] = run::version();
  report["scenario"] = options.file;
  report["kind"] = kind;
  report["status"] = failure ? "computation_failure" : "complete";
  report["output"] = output_path(options).string();
  if (failure) report["failure"] = {{"reason", *failure}};
}

}  // namespace raildyn::cli
