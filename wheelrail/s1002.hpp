#pragma once
// S1002 wheel profile (EN 13715), sections A-H, exactly as the standard's
// closed-form definition (docs/theory/wheelrail.md#profiles). Coordinates of the
// standard: s [mm] from the taping line, positive toward the field side,
// -70 mm at the flange back; z [mm] positive toward the flange tip.

#include <array>
#include <memory>

#include "wheelrail/profile.hpp"

namespace raildyn::wheelrail {

namespace s1002 {
/// Section bounds [mm], from the flange back (H) to the field side (A):
/// section k spans [bounds[k], bounds[k+1]) with sections ordered H, G, F, E,
/// D, C, B, A.
inline constexpr std::array<double, 9> kBoundsMm = {
    -70.0, -62.764705882, -49.662510381, -39.764473993, -38.426669071,
    -35.0, -26.0,         32.15796,      60.0};
inline constexpr std::array<char, 8> kSectionNames = {'H', 'G', 'F', 'E', 'D', 'C', 'B', 'A'};

/// Height [mm], slope [-] and second derivative [1/mm] of section `k`
/// (index into kSectionNames) at s [mm], evaluated by that section's formula
/// even outside its bounds (used to check continuity at the bounds).
ProfilePoint section_mm(int k, double s_mm);
}  // namespace s1002

/// The S1002 wheel profile as a Profile (SI: u = s in m, z in m).
std::unique_ptr<Profile> make_s1002();

}  // namespace raildyn::wheelrail
