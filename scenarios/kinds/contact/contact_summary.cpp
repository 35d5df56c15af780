#include "scenarios/kinds/contact/contact_summary.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace raildyn::contact {
namespace {

std::string key_of(double amplitude) { return fmt::format("conicity_{:g}mm", amplitude * 1e3); }

}  // namespace

std::vector<std::string> summary_keys(const ContactSetup& setup) {
  std::vector<std::string> keys;
  for (double a : setup.amplitudes) keys.push_back(key_of(a));
  return keys;
}

nlohmann::json summary_json(const ContactSetup& setup, const ContactResult& result) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < setup.amplitudes.size(); ++i) {
    const bool computed = i < result.conicity.size() && std::isfinite(result.conicity[i].tan_gamma_e);
    j[key_of(setup.amplitudes[i])] = computed ? nlohmann::json(result.conicity[i].tan_gamma_e) : nlohmann::json();
  }
  return j;
}

}  // namespace raildyn::contact
