#pragma once
// Every default of the simulator, the renderer and the workspace, written once here. A scenario file may
// override any field under `settings:`; the effective values are saved next to every output.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace plga {

class YamlView;

/// The VIMA-Bench tabletop.
struct Workspace {
  double x_min = 0.25, x_max = 0.75;  ///< m, forward from the robot base
  double y_min = -0.5, y_max = 0.5;   ///< m, left positive
  /// Discrete object locations used by the PLGA scenes (1-based in scenario files), m.
  std::vector<Eigen::Vector2d> locations = {
      {0.344, -0.266}, {0.344, 0.125}, {0.625, -0.266}, {0.625, 0.125}, {0.4375, -0.0625}};
};

struct SimSettings {
  double timestep = 1.0 / 240.0;    ///< s, one physics step (VIMA-Bench runs at 240 Hz)
  int solver_iterations = 10;       ///< constraint solver iterations per step (Bullet's default)
  double gravity = 9.81;            ///< m/s^2, pulling down
  double rolling_friction = 0.002;  ///< m, stops round bodies rolling for ever
  double linear_damping = 0.05;     ///< fraction of linear velocity lost per second
  double angular_damping = 0.3;     ///< fraction of angular velocity lost per second (rocking fruit settles)
  double descend_speed = 0.5;       ///< m/s, effector going down to a grasp or a placement
  double touch_speed = 0.05;        ///< m/s, the last approach_gap before touching anything
  double approach_gap = 0.015;      ///< m, above the highest surface below, where the slow approach starts
  double lift_speed = 0.6;          ///< m/s, effector going up
  double move_speed = 1.2;          ///< m/s, effector moving across the table
  double turn_speed = 3.0;          ///< rad/s, effector turning about z
  double acceleration = 4.0;        ///< m/s^2, effector speeding up and slowing down
  double carry_height = 0.16;       ///< m, effector height while moving across
  double lowest_tip = 0.002;        ///< m, effector tip never goes below this height
  int settle_steps = 720;           ///< at most this many steps after release for bodies to come to rest
  double rest_speed = 0.02;         ///< m/s, a body slower than this is at rest
  int sample_every = 4;             ///< record the effector position every this many steps
  int max_phase_steps = 2400;       ///< a primitive phase that has not finished by then is a failure (10 s)
};

struct RenderSettings {
  int width = 256;                                      ///< px, image columns, along y
  int height = 128;                                     ///< px, image rows, along x
  double tile_size = 0.10;                              ///< m of object surface one texture image covers
  Eigen::Vector3d table_color = {0.40, 0.37, 0.33};     ///< linear RGB 0..1
  Eigen::Vector3d light_direction = {0.35, 0.25, 1.0};  ///< towards the light, world frame
  double ambient = 0.45;                                ///< share of light that reaches every face
};

struct Settings {
  Workspace workspace;
  SimSettings sim;
  RenderSettings render;
};

/// Apply a `settings:` block strictly: unknown keys and bad values are UserErrors with file:line:col.
void apply_settings(Settings& settings, const YamlView& block);
nlohmann::json to_json(const Settings& settings);

}  // namespace plga
