#include "scenarios/run/expectations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "scenarios/input/any_quantity.hpp"

namespace raildyn {
namespace {

using input::Kind;

std::string unit_word(const std::string& unit) { return unit.empty() ? "a bare number" : "'" + unit + "'"; }

// Keys sharing the longest dotted prefix with `key` (its damper, case, ...), else all.
std::vector<std::string> nearby_keys(const std::string& key, const std::vector<std::string>& keys) {
  for (std::size_t dot = key.rfind('.'); dot != std::string::npos && dot > 0; dot = key.rfind('.', dot - 1)) {
    std::vector<std::string> near;
    for (const auto& k : keys)
      if (k.compare(0, dot + 1, key, 0, dot + 1) == 0) near.push_back(k);
    if (!near.empty()) return near;
  }
  return keys;
}

std::string list_keys(const std::vector<std::string>& keys, std::size_t limit) {
  std::string out;
  for (std::size_t i = 0; i < keys.size() && i < limit; ++i) out += (i ? ", " : "") + keys[i];
  if (keys.size() > limit) out += fmt::format(", ... ({} more; `raildyn check FILE --summary-keys` lists them)",
                                              keys.size() - limit);
  return out;
}

/// Sets e.written_unit and e.written_scale from e.value_text ("387.4 km/h": "km/h",
/// 1/3.6), so results are shown in the unit the file uses.
void written_unit(Expectation& e) {
  const char* begin = e.value_text.c_str();
  char* end = nullptr;
  std::strtod(begin, &end);
  std::string unit(end);
  unit.erase(0, unit.find_first_not_of(' '));
  if (unit.empty()) return;
  e.written_unit = unit;
  e.written_scale = input::parse_any_quantity("1 " + unit).value;
}

}  // namespace

std::vector<ExpectationEntry> read_expectations(input::Reader& root) {
  std::vector<ExpectationEntry> entries;
  for (auto& item : root.sequence("expect")) {
    Expectation e;
    item.field("key", e.key);
    item.field("value", e.value_text);
    item.field("tolerance", e.tolerance_text);
    std::optional<input::AnyQuantity> value;
    try {
      value = input::parse_any_quantity(e.value_text);
      e.value = value->value;
      e.unit = value->unit;
      written_unit(e);
    } catch (const input::UnitError& error) {
      if (!e.value_text.empty()) item.error("value", error.what());
    }
    if (!e.tolerance_text.empty() && e.tolerance_text.back() == '%') {
      e.relative = true;
      try {
        e.tolerance = input::parse_quantity(e.tolerance_text, Kind::dimensionless);
      } catch (const input::UnitError& error) {
        item.error("tolerance", error.what());
      }
    } else if (!e.tolerance_text.empty()) {
      try {
        const input::AnyQuantity tolerance = input::parse_any_quantity(e.tolerance_text);
        e.tolerance = tolerance.value;
        if (value && tolerance.unit != value->unit)
          item.error("tolerance", fmt::format("expected an absolute tolerance in the unit of the value ({}) or a "
                                              "relative one in %, got '{}' ({})",
                                              unit_word(value->unit), e.tolerance_text, unit_word(tolerance.unit)));
      } catch (const input::UnitError& error) {
        item.error("tolerance", std::string(error.what()) + ", or a relative tolerance such as '0.5 %'");
      }
    }
    if (e.tolerance < 0.0) item.error("tolerance", fmt::format("expected >= 0, got '{}'", e.tolerance_text));
    entries.push_back({std::move(e), item});
  }
  return entries;
}

std::vector<Expectation> check_expectation_keys(std::vector<ExpectationEntry>& entries,
                                                const std::vector<std::string>& keys, std::string_view kind) {
  std::vector<Expectation> out;
  for (auto& entry : entries) {
    const std::string& key = entry.expectation.key;
    if (keys.empty()) {
      entry.reader.error("key", fmt::format("kind {} reports no summary yet, so it cannot carry expect:", kind));
    } else if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      entry.reader.error("key", fmt::format("'{}' is not a key of this {} scenario's summary; keys available: {}", key,
                                            kind, list_keys(nearby_keys(key, keys), 24)));
    }
    out.push_back(entry.expectation);
  }
  return out;
}

std::vector<ExpectationOutcome> check_expectations(const std::vector<Expectation>& expectations,
                                                   const nlohmann::json& summary) {
  std::vector<ExpectationOutcome> outcomes;
  for (const auto& e : expectations) {
    ExpectationOutcome o{e, std::nullopt, e.relative ? e.tolerance * std::abs(e.value) : e.tolerance, NAN, false};
    if (summary.is_object() && summary.contains(e.key) && summary[e.key].is_number()) {
      o.got = summary[e.key].get<double>();
      o.margin = o.allowed - std::abs(*o.got - e.value);
      o.passed = o.margin >= 0.0;
    }
    outcomes.push_back(std::move(o));
  }
  return outcomes;
}

std::string format_expectation_table(const std::vector<std::pair<std::string, ExpectationOutcome>>& rows,
                                     std::string_view first_title) {
  std::size_t first = first_title.size(), key = 3, expected = 8, tolerance = 9;
  for (const auto& [name, o] : rows) {
    first = std::max(first, name.size());
    key = std::max(key, o.expectation.key.size());
    expected = std::max(expected, o.expectation.value_text.size());
    tolerance = std::max(tolerance, o.expectation.tolerance_text.size());
  }
  const auto row = [&](std::string_view a, std::string_view b, std::string_view c, std::string_view d,
                       std::string_view e, std::string_view f, std::string_view g) {
    std::string line = first_title.empty() ? "  " : fmt::format("{:<{}}  ", a, first);
    return line + fmt::format("{:<{}}  {:>{}}  {:>{}}  {:>16}  {:>14}  {}\n", b, key, c, expected, d, tolerance, e, f, g);
  };
  std::string out = row(first_title, "key", "expected", "tolerance", "got", "margin", "result");
  for (const auto& [name, o] : rows) {
    const Expectation& e = o.expectation;
    const std::string unit = e.written_unit.empty() ? "" : " " + e.written_unit;
    const std::string got = o.got ? fmt::format("{:.7g}{}", *o.got / e.written_scale, unit) : "no value";
    std::string margin = "-";
    if (o.got)
      margin = e.relative && e.value != 0.0 ? fmt::format("{:+.3g} %", 100.0 * o.margin / std::abs(e.value))
                                            : fmt::format("{:+.3g}{}", o.margin / e.written_scale, unit);
    out += row(name, e.key, e.value_text, e.tolerance_text, got, margin, o.passed ? "pass" : "FAIL");
  }
  return out;
}

nlohmann::json expectations_json(const std::vector<ExpectationOutcome>& outcomes) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& o : outcomes)
    out.push_back({{"key", o.expectation.key},
                   {"expected", o.expectation.value},
                   {"unit", o.expectation.unit},
                   {"tolerance", o.expectation.tolerance},
                   {"relative", o.expectation.relative},
                   {"got", o.got ? nlohmann::json(*o.got) : nlohmann::json()},
                   {"margin", o.got ? nlohmann::json(o.margin) : nlohmann::json()},
                   {"passed", o.passed}});
  return out;
}

}  // namespace raildyn
