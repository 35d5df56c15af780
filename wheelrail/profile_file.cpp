#include "wheelrail/profile_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "wheelrail/sampled_profile.hpp"

namespace raildyn::wheelrail {
namespace {

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  std::ostringstream o;
  o << path << ':' << line << ": " << what;
  throw std::runtime_error(o.str());
}

std::optional<double> unit_factor(const std::string& unit) {
  if (unit == "mm") return 1e-3;
  if (unit == "m") return 1.0;
  return std::nullopt;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

double parse_number(const std::string& path, std::size_t line, const std::string& token,
                    const char* column) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end == token.c_str() || *end != '\0' || errno == ERANGE) {
    fail(path, line, std::string(column) + " value '" + token + "': expected a number");
  }
  if (!std::isfinite(v)) {
    fail(path, line, std::string(column) + " value '" + token + "': expected a finite number");
  }
  return v;
}

struct Point {
  double u, z;
  std::size_t line;
};

}  // namespace

std::unique_ptr<Profile> read_profile_file(const std::string& path,
                                           const ProfileFileOptions& options) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open the profile file");

  std::optional<double> fu, fz;
  std::vector<Point> pts;
  std::string raw;
  std::size_t line = 0;
  while (std::getline(in, raw)) {
    ++line;
    std::string text = trim(raw);
    if (text.empty()) continue;
    if (text[0] == '#') {
      const std::string body = trim(text.substr(1));
      if (body.rfind("units:", 0) == 0) {
        std::istringstream u(body.substr(6));
        std::string lateral, vertical, extra;
        u >> lateral >> vertical >> extra;
        fu = unit_factor(lateral);
        fz = unit_factor(vertical);
        if (!fu || !fz || !extra.empty()) {
          fail(path, line, "units '" + trim(body.substr(6)) +
                               "': expected two units, lateral then vertical, each mm or m");
        }
      }
      continue;
    }
    if (!fu) fail(path, line, "data before the units line: expected '# units: <lateral> <vertical>' first");
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream cols(text);
    std::string a, b, extra;
    cols >> a >> b >> extra;
    if (b.empty() || !extra.empty()) {
      // Appended, not `"'" + trim(raw)`: that trips GCC 12's -Wrestrict false positive (GCC bug 105651).
      std::string message = "'";
      message += trim(raw);
      message += "': expected two columns (lateral, vertical)";
      fail(path, line, message);
    }
    pts.push_back({parse_number(path, line, a, "lateral") * *fu,
                   parse_number(path, line, b, "vertical") * *fz, line});
  }
  if (!fu) fail(path, line, "no units declared: expected a line '# units: <lateral> <vertical>' (mm or m)");
  if (pts.size() < 4) {
    fail(path, line, "found " + std::to_string(pts.size()) + " points, expected at least 4");
  }

  const bool increasing = pts[1].u > pts[0].u;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double step = pts[i].u - pts[i - 1].u;
    std::ostringstream o;
    if (step == 0.0 || (step > 0.0) != increasing) {
      o << "lateral " << pts[i].u << " m after " << pts[i - 1].u << " m (line " << pts[i - 1].line
        << "): the profile folds back or repeats a point; expected strictly "
        << (increasing ? "increasing" : "decreasing") << " lateral coordinates";
      fail(path, pts[i].line, o.str());
    }
    if (std::abs(step) > options.max_gap) {
      o << "gap of " << std::abs(step) << " m from lateral " << pts[i - 1].u << " m (line "
        << pts[i - 1].line << "): expected steps of at most " << options.max_gap << " m";
      fail(path, pts[i].line, o.str());
    }
  }
  if (!increasing) std::reverse(pts.begin(), pts.end());
  std::vector<double> u, z;
  for (const Point& p : pts) {
    u.push_back(p.u);
    z.push_back(p.z);
  }
  return make_sampled_profile(std::move(u), std::move(z), "measured profile " + path);
}

}  // namespace raildyn::wheelrail
