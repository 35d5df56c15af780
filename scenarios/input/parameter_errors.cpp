#include "scenarios/input/parameter_errors.hpp"

#include <charconv>
#include <vector>

namespace raildyn::input {

std::string key_path_of(std::string_view field, std::span<const FieldRename> renames) {
  for (const FieldRename& r : renames)
    if (field.starts_with(r.field)) return std::string(r.key) + std::string(field.substr(r.field.size()));
  return std::string(field);
}

void error_at_path(Reader& reader, std::string_view path, std::string message) {
  const auto dot = path.find('.');
  if (dot != std::string_view::npos) {
    const std::string_view head = path.substr(0, dot);
    const auto open = head.find('[');
    if (open != std::string_view::npos && head.back() == ']') {  // "segments[1].radius": the list's entry 1
      std::size_t index = 0;
      const std::string_view digits = head.substr(open + 1, head.size() - open - 2);
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      std::vector<Reader> items = reader.sequence(head.substr(0, open));
      if (ec == std::errc() && end == digits.data() + digits.size() && index < items.size()) {
        error_at_path(items[index], path.substr(dot + 1), std::move(message));
        return;
      }
      reader.error(head.substr(0, open), std::string(path.substr(dot + 1)) + " of entry " + std::string(digits) +
                                             ": " + std::move(message));
      return;
    }
    Reader child = reader.child(head);  // the same mapping the loader read
    error_at_path(child, path.substr(dot + 1), std::move(message));
    return;
  }
  const auto bracket = path.find('[');
  if (bracket != std::string_view::npos && path.back() == ']') {
    const std::string_view entry = path.substr(bracket + 1, path.size() - bracket - 2);
    reader.error(path.substr(0, bracket), std::move(message) + " (entry " + std::string(entry) + ")");
    return;
  }
  reader.error(path, std::move(message));
}

void report_parameter_errors(Reader& reader, const damper::ParameterErrors& errors,
                             std::span<const FieldRename> renames) {
  for (const damper::ParameterError& e : errors) error_at_path(reader, key_path_of(e.field(), renames), e.message());
}

}  // namespace raildyn::input
