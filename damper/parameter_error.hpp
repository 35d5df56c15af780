#pragma once
// A model parameter outside the model's domain, named by its field path in the
// parameter struct ("orifice3.diameter", "fluid.viscosity_2",
// "relief.base_compression.length", "table.forces[2]"). The models check their
// parameters once, here; an input loader maps the field path to the key that
// gave the value and reports it there as `file:line:col: key.path: message`.

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace raildyn::damper {

class ParameterError : public std::invalid_argument {
 public:
  /// `model` names the parameter set in what() ("hydraulic damper", "Maxwell damper");
  /// `field` is the field path; `message` says what was expected and what was found
  /// ("expected > 0 m, got -0.0004 m").
  ParameterError(std::string_view model, std::string field, std::string message)
      : std::invalid_argument(std::string(model) + " parameter " + field + ": " + message),
        field_(std::move(field)),
        message_(std::move(message)) {}

  /// The field path, e.g. "orifice3.diameter".
  const std::string& field() const { return field_; }
  /// What was expected and found, without the field: "expected > 0 m, got -0.0004 m".
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

/// Every parameter error of one parameter set, in the order the model checks them.
using ParameterErrors = std::vector<ParameterError>;

/// "expected <expected>, got <value>[ <unit>]", the value to 6 significant digits.
inline std::string expected_got(std::string_view expected, double value, std::string_view unit = {}) {
  std::ostringstream o;
  o.precision(6);
  o << "expected " << expected << ", got " << value;
  if (!unit.empty()) o << " " << unit;
  return o.str();
}

/// A number to 6 significant digits, for messages.
inline std::string number(double value) {
  std::ostringstream o;
  o.precision(6);
  o << value;
  return o.str();
}

}  // namespace raildyn::damper
