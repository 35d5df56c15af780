#pragma once
// One HDF5 result file per run, written under a temporary name and renamed
// to its final name only when complete, so a killed run never leaves a
// truncated file where a complete one is expected.

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace raildyn::io {

class ResultFile {
 public:
  /// Creates `<final_path>.partial-<pid>` beside final_path. Throws std::runtime_error.
  explicit ResultFile(std::filesystem::path final_path);
  /// Removes the temporary file unless commit() succeeded.
  ~ResultFile();
  ResultFile(const ResultFile&) = delete;
  ResultFile& operator=(const ResultFile&) = delete;

  /// String attribute on a group ("/" is the root); groups are created as needed.
  void set_attribute(const std::string& group, const std::string& name, const std::string& value);
  /// Numeric attribute on a group, with its SI unit in a sibling attribute `<name>_units`.
  void set_attribute(const std::string& group, const std::string& name, double value, const std::string& units);
  /// 1-D float64 dataset at `path` ("group/sub/name") with a `units` attribute.
  void write_dataset(const std::string& path, std::span<const double> data, const std::string& units);
  /// 1-D variable-length UTF-8 string dataset.
  void write_strings(const std::string& path, const std::vector<std::string>& values);

  /// Closes the file and renames it to its final name.
  void commit();
  const std::filesystem::path& final_path() const { return final_path_; }

 private:
  long long ensure_group(const std::string& group);  // returns an open hid_t (caller closes)
  std::filesystem::path final_path_;
  std::filesystem::path temp_path_;
  long long file_ = -1;  // hid_t
  bool committed_ = false;
};

}  // namespace raildyn::io
