#include "scenarios/vehicle_run/vehicle_input.hpp"

#include "scenarios/input/vehicle_loader.hpp"

namespace raildyn::vehicle_run {

std::vector<std::string> variant_names(input::Reader& vehicle) { return vehicle.child("yaw_damper_variants").keys(); }

vehicle::VehicleParams read_vehicle_variant(const std::filesystem::path& file, std::vector<input::Override> overrides,
                                            const std::string& variant) {
  overrides.push_back({"vehicle.yaw_damper", variant});
  input::Reader again = input::Reader::open(file, std::move(overrides));
  input::Reader vehicle_reader = again.component("vehicle");
  vehicle::VehicleParams p;
  input::read_vehicle(vehicle_reader, p);
  return p;
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t b = 0, e; b < text.size(); b = e + 1) {
    e = text.find_first_of(" ,", b);
    if (e == std::string::npos) e = text.size();
    if (e > b) out.push_back(text.substr(b, e - b));
  }
  return out;
}

}  // namespace raildyn::vehicle_run
