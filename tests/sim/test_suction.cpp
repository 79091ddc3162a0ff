#include <catch2/catch.hpp>

#include "config/catalog.hpp"
#include "sim/suction.hpp"
#include "sim/world.hpp"

using plga::Catalog;
using plga::Pose;
using plga::sim::Suction;
using plga::sim::World;

namespace {

Pose at(double x, double y, double yaw = 0.0) {
  Pose p;
  p.position = {x, y, 0.0};
  p.orientation = plga::quat_from_yaw(yaw);
  return p;
}

plga::SimSettings settings() { return plga::SimSettings{}; }

}  // namespace

TEST_CASE("bodies rest on the table where they were put") {
  World world(Catalog::standard(), settings());
  const int block = world.add(Catalog::standard().type("block"), at(0.4, 0.1, 0.3));
  const int tomato = world.add(Catalog::standard().type("tomato"), at(0.6, -0.2));
  world.step(480);
  REQUIRE(world.pose(block).position.isApprox(Eigen::Vector3d(0.4, 0.1, 0.0), 2e-3));
  REQUIRE(plga::yaw_of(world.pose(block).orientation) == Approx(0.3).margin(5e-3));
  REQUIRE((world.pose(tomato).position - Eigen::Vector3d(0.6, -0.2, 0.0)).norm() < 2e-3);
  REQUIRE(world.at_rest(1e-3));
  REQUIRE(world.steps_taken() == 480);
}

TEST_CASE("suction picks a block and puts it down where asked, stepped physically") {
  World world(Catalog::standard(), settings());
  const int block = world.add(Catalog::standard().type("block"), at(0.35, -0.25));
  const int other = world.add(Catalog::standard().type("star"), at(0.62, 0.12));
  Suction suction(world, 0.35, -0.25, 0.0);
  const auto result = suction.pick_and_place({0.35, -0.25, 0.0}, {0.6, 0.2, 0.5});
  REQUIRE(result.outcome == "ok");
  REQUIRE(result.grasped == block);
  REQUIRE(result.released);
  const Pose end = world.pose(block);
  REQUIRE((end.position.head<2>() - Eigen::Vector2d(0.6, 0.2)).norm() < 0.01);
  REQUIRE(end.position.z() == Approx(0.0).margin(2e-3));
  INFO("yaw " << plga::yaw_of(end.orientation));
  REQUIRE(plga::yaw_of(end.orientation) == Approx(0.5).margin(0.05));  // the tip turned while carrying
  REQUIRE((world.pose(other).position.head<2>() - Eigen::Vector2d(0.62, 0.12)).norm() < 1e-3);

  // the trajectory is the executed tip path: it rises to carry height and ends above the place
  const auto& path = result.trajectory.effector;
  REQUIRE(result.trajectory.steps > 200);
  REQUIRE(path.size() > 50);
  double highest = 0.0, lowest = 1.0;
  for (const auto& p : path) highest = std::max(highest, p.z()), lowest = std::min(lowest, p.z());
  REQUIRE(highest == Approx(world.settings().carry_height));
  REQUIRE(lowest == Approx(0.05).margin(0.005));  // the top of a 5 cm block
  REQUIRE((path.back().head<2>() - Eigen::Vector2d(0.6, 0.2)).norm() < 1e-6);
}

TEST_CASE("a pick over empty table grasps nothing and says so") {
  World world(Catalog::standard(), settings());
  world.add(Catalog::standard().type("block"), at(0.35, -0.25));
  Suction suction(world, 0.5, 0.3, 0.0);
  const auto result = suction.pick_and_place({0.5, 0.3, 0.0}, {0.6, 0.2, 0.0});
  REQUIRE(result.grasped == -1);
  REQUIRE_FALSE(result.released);
  REQUIRE(result.outcome == "nothing graspable under the pick pose");
}

TEST_CASE("fixtures cannot be grasped and never move") {
  World world(Catalog::standard(), settings());
  const int pad = world.add(Catalog::standard().type("square"), at(0.45, 0.0));
  Suction suction(world, 0.45, 0.0, 0.0);
  const auto result = suction.pick_and_place({0.45, 0.0, 0.0}, {0.6, 0.2, 0.0});
  REQUIRE(result.grasped == -1);
  REQUIRE((world.pose(pad).position - Eigen::Vector3d(0.45, 0.0, 0.0)).norm() < 1e-6);
}

TEST_CASE("the same actions give a bit-identical world") {
  auto run = [] {
    World world(Catalog::standard(), settings());
    world.add(Catalog::standard().type("tomato"), at(0.35, 0.12, 0.2));
    world.add(Catalog::standard().type("letter T"), at(0.62, -0.26, -0.4));
    world.add(Catalog::standard().type("square"), at(0.44, -0.06));
    Suction suction(world, 0.35, 0.12, 0.2);
    suction.pick_and_place({0.35, 0.12, 0.2}, {0.44, -0.06, 0.2});
    return world.state_hash();
  };
  REQUIRE(run() == run());
}
