// Seed 003 Sec. 4.1, Eq. 1-7: the equivalence ratio that compares a small surrogate receiver at
// a short distance with a full-size receiver at the contact distance (same camera, same
// horizontal field of view, receiver centred in it).
#pragma once

namespace vtr {

/// Eq. 1: width of the horizontal field of view at distance d, 2 d tan(theta / 2), metres.
/// Preconditions: distance_m > 0, 0 < fov_rad < pi (else std::invalid_argument).
double fov_width_m(double distance_m, double fov_rad);

/// Eq. 2-3: wingspan / (2 d tan(theta / 2)), the fraction of the image width the wingspan fills.
/// Preconditions: wingspan_m >= 0, distance_m > 0, 0 < fov_rad < pi.
double equivalence_ratio(double wingspan_m, double distance_m, double fov_rad);

/// Eq. 4: wingspan / (2 d), Eq. 3 without the constant 1 / tan(theta / 2); the form the seed
/// uses when both situations share theta (Eq. 5: 16.16 m at 30 m gives 0.269).
/// Preconditions: wingspan_m >= 0, distance_m > 0.
double equivalence_ratio(double wingspan_m, double distance_m);

/// Eq. 6: the distance at which `wingspan_m` gives the Eq. 4 ratio `ratio`, wingspan / (2 ratio),
/// metres (Eq. 7: 1.842 m at 0.269 gives 3.42 m). Preconditions: wingspan_m >= 0, ratio > 0.
double equivalent_distance_m(double wingspan_m, double ratio);

/// Eq. 3 solved for d: wingspan / (2 ratio tan(theta / 2)), metres, for a ratio from Eq. 3.
/// Preconditions: wingspan_m >= 0, ratio > 0, 0 < fov_rad < pi.
double equivalent_distance_m(double wingspan_m, double ratio, double fov_rad);

}  // namespace vtr
