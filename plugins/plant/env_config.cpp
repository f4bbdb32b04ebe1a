#include "env_config.hpp"

#include <cmath>
#include <vector>

namespace pneuma::plant {

namespace {
std::vector<double> to_vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

EnvironmentParams configure_environment(Config& c, const std::string& default_preset) {
  std::vector<std::string> names;
  for (auto n : environment_preset_names()) names.emplace_back(n);
  const std::string preset = c.choice(
      "env", {.def = default_preset, .choices = names,
              .doc = "environment preset: none | paper_fixed, paper_moving (eq. 2, K_e = 10 N/mm, point (15, 0, "
                     "98.87) mm or X_b = 10 sin(πt/10) + 20 mm) | paper_eq27_fixed, paper_eq27_moving (eq. 27) | "
                     "rubber_ball, plastic_box, tong (hand-held objects at θ_Y = 15°, seeded wander) | wall (plane "
                     "X = 15 mm); every env_* parameter below defaults to the preset's value"});
  EnvironmentParams d;
  environment_preset(preset, d);
  EnvironmentParams e = d;
  e.enabled = preset != "none";

  e.geometry = c.choice("env_geometry", {.def = d.geometry == ContactGeometry::arc ? "arc" : "plane",
                                          .choices = {"arc", "plane"},
                                          .doc = "arc: penetration R(θ − θ_e) along the path (DESIGN §4.10); "
                                                 "plane: depth past a surface with normal env_normal"}) == "arc"
                   ? ContactGeometry::arc
                   : ContactGeometry::plane;
  e.axis = c.choice("env_axis", {.def = d.axis == 1 ? "y" : "x", .choices = {"x", "y"},
                                 .doc = "joint axis the arc contact and the moving path belong to"}) == "y"
               ? 1
               : 0;
  e.side = c.choice("env_side", {.def = d.side > 0 ? "positive" : "negative", .choices = {"positive", "negative"},
                                 .doc = "arc: the environment is met by increasing (positive) or decreasing θ"}) ==
                   "positive"
               ? 1.0
               : -1.0;
  const auto pos = c.reals("env_position", {.def = to_vec(d.position_m), .unit = "m", .min = -1.0, .max = 1.0,
                                            .size = 3, .doc = "fixed rest point of the environment (joint frame)"});
  e.position_m = Vec3(pos[0], pos[1], pos[2]);
  const auto nrm = c.reals("env_normal", {.def = to_vec(d.normal), .min = -1.0, .max = 1.0, .size = 3,
                                          .doc = "plane: outward normal, towards the free side (normalised)"});
  e.normal = Vec3(nrm[0], nrm[1], nrm[2]);
  e.path = c.choice("env_path", {.def = d.path == EnvPath::fixed ? "fixed" : "sine", .choices = {"fixed", "sine"},
                                 .doc = "sine: lateral coordinate c + A sin(ωt + φ) on a circle (DESIGN §4.8)"}) ==
                   "fixed"
               ? EnvPath::fixed
               : EnvPath::sine;
  e.path_center_m = c.real("env_path_center", {.def = d.path_center_m, .unit = "m", .min = -0.5, .max = 0.5,
                                               .doc = "c of the moving path (paper: 20 mm)"});
  e.path_amplitude_m = c.real("env_path_amplitude", {.def = d.path_amplitude_m, .unit = "m", .min = 0.0, .max = 0.5,
                                                     .doc = "A of the moving path (paper: 10 mm)"});
  e.path_omega_rad_s = c.real("env_path_omega", {.def = d.path_omega_rad_s, .unit = "rad/s", .min = 0.0, .max = 1e3,
                                                 .doc = "ω of the moving path (paper: π/10 rad/s)"});
  e.path_phase_rad = c.real("env_path_phase", {.def = d.path_phase_rad, .unit = "rad", .min = -10.0, .max = 10.0,
                                               .doc = "φ of the moving path"});
  e.path_radius_m = c.real("env_path_radius", {.def = d.path_radius_m, .unit = "m", .min = 1e-3, .max = 1.0,
                                               .doc = "radius of the circle the moving point stays on (paper: 100 mm)"});
  e.k_linear_n_m = c.real("env_k_linear", {.def = d.k_linear_n_m, .unit = "N/m", .min = 0.0, .max = 1e8,
                                           .doc = "linear stiffness K_e of eq. 2 (paper: 10 N/mm)"});
  e.k_cubic_n_m3 = c.real("env_k_cubic", {.def = d.k_cubic_n_m3, .unit = "N/m^3", .min = 0.0, .max = 1e14,
                                          .doc = "cubic stiffness K_e of eq. 27 (paper: mean 15 N/mm^3)"});
  e.damping_n_s_m = c.real("env_damping", {.def = d.damping_n_s_m, .unit = "N*s/m", .min = 0.0, .max = 1e5,
                                           .doc = "C_e (eq. 27: 0.01 N*s/mm)"});
  e.mass_kg = c.real("env_mass", {.def = d.mass_kg, .unit = "N*s^2/m", .min = 0.0, .max = 100.0,
                                  .doc = "M_e in N*s^2/m = kg (eq. 27: 0.001 N*s^2/mm); > 0 makes the surface a mass"});
  e.k_mod_amplitude = c.real("env_k_mod_amplitude", {.def = d.k_mod_amplitude, .min = 0.0, .max = 10.0,
                                                     .doc = "a of K(t) = max(floor, 1 + a sin(ω_k t + φ_k)) (eq. 27: 1)"});
  e.k_mod_omega_rad_s = c.real("env_k_mod_omega", {.def = d.k_mod_omega_rad_s, .unit = "rad/s", .min = 0.0,
                                                   .max = 1e3, .doc = "ω_k (eq. 27: π/10 rad/s)"});
  e.k_mod_phase_rad = c.real("env_k_mod_phase", {.def = d.k_mod_phase_rad, .unit = "rad", .min = -10.0, .max = 10.0,
                                                 .doc = "φ_k"});
  e.k_floor = c.real("env_k_floor", {.def = d.k_floor,
                                     .max = 1.0,
                                     .above = 0.0,
                                     .doc = "floor of K(t) as a fraction of the stiffness (DESIGN §4.9: clip > 0)"});
  e.contact_stiffness_n_m = c.real("env_contact_stiffness", {.def = d.contact_stiffness_n_m, .unit = "N/m", .min = 1.0,
                                                             .max = 1e8, .doc = "penalty contact to a massive surface"});
  e.contact_damping_n_s_m = c.real("env_contact_damping", {.def = d.contact_damping_n_s_m, .unit = "N*s/m", .min = 0.0,
                                                           .max = 1e5, .doc = "damping of that penalty contact"});
  e.wander_std_m = c.real("env_wander_std", {.def = d.wander_std_m, .unit = "m", .min = 0.0, .max = 0.05,
                                             .doc = "stationary std of the hand-held wander of the rest point"});
  e.wander_tau_s = c.real("env_wander_tau", {.def = d.wander_tau_s, .unit = "s", .min = 1e-3, .max = 1e3,
                                             .doc = "correlation time of the wander (Ornstein–Uhlenbeck)"});
  if (e.enabled && e.geometry == ContactGeometry::plane && e.normal.norm() < 1e-9)
    c.error("parameter 'env_normal' must not be the zero vector for env_geometry: plane");
  if (e.enabled && e.path == EnvPath::sine &&
      std::abs(e.path_center_m) + e.path_amplitude_m >= e.path_radius_m)
    c.error(
        "parameters must satisfy |env_path_center| + env_path_amplitude < env_path_radius (the moving path "
        "stays on its circle); got env_path_center = " +
        std::to_string(e.path_center_m) + " m, env_path_amplitude = " + std::to_string(e.path_amplitude_m) +
        " m, env_path_radius = " + std::to_string(e.path_radius_m) + " m");
  return e;
}

}  // namespace pneuma::plant
