#include "envs/place.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "envs/common.hpp"
#include "sim/suction.hpp"
#include "sim/world.hpp"

namespace plga::envs {

void PlaceEnv::validate(const Scenario& scenario) const {
  check_roles(scenario, catalog_,
              {{"held", 1, 1, true}, {"target", 1, 1000}, {"other", 0, 1000}, {"distractor", 0, 1000}});
}

namespace {
// onto the object of `scene` nearest to (or farthest from) the held one among those `allowed` says yes to
template <class Allowed>
const ObjectSpec* surface(const Scene& scene, Allowed allowed, bool far = false) {
  const ObjectSpec* held = scene.find_role("held");
  PLGA_CHECK(held != nullptr, "validated place scenes have a held object");
  const Eigen::Vector2d from = held->pose.position.head<2>();
  const ObjectSpec* best = nullptr;
  for (const auto& t : scene.objects) {
    if (&t == held || !allowed(t)) continue;
    const double d = (t.pose.position.head<2>() - from).norm(),
                 b = best ? (best->pose.position.head<2>() - from).norm() : 0;
    if (!best || (far ? d > b : d < b)) best = &t;
  }
  if (!best) best = scene.find_role("target");
  PLGA_CHECK(best != nullptr, "validated place scenes have a target");
  return best;
}

template <class Allowed>
Action put_down(const Catalog& catalog, const Scene& scene, Allowed allowed, bool far = false) {
  const ObjectSpec* onto = surface(scene, allowed, far);
  return carry(catalog, *scene.find_role("held"), Eigen::Vector2d(onto->pose.position.x(), onto->pose.position.y()));
}
}  // namespace

Action PlaceEnv::oracle(const Scene& scene) const {
  return put_down(catalog_, scene, [](const ObjectSpec& o) { return o.role == "target"; });
}

Action PlaceEnv::language_only(const Scene& scene) const {
  return put_down(catalog_, scene,
                  [&](const ObjectSpec& o) { return scenario_.language_relevant.matches(o.type, o.texture); });
}

std::vector<Constant> PlaceEnv::constants(const Scene& scene) const {
  auto allowed = [&](const ObjectSpec& o) { return scenario_.language_relevant.matches(o.type, o.texture); };
  return {{"nearest", language_only(scene)}, {"farthest", put_down(catalog_, scene, allowed, true)}};
}

std::vector<ChoiceRole> PlaceEnv::choice_roles() const { return {{"onto", true}}; }

Choice PlaceEnv::oracle_choice(const Scene& scene) const {
  const ObjectSpec* onto = surface(scene, [](const ObjectSpec& o) { return o.role == "target"; });
  return {{{thing_of(things(scene), static_cast<int>(onto - scene.objects.data()))}}};
}

Action PlaceEnv::ground(const Scene& scene, const Choice& choice) const {
  PLGA_CHECK(choice.chosen.size() == 1 && choice.chosen[0].size() == 1, "a place choice is one thing to put it on");
  const auto all = things(scene);
  return carry(catalog_, *scene.find_role("held"),
               centre_of(scene, all[static_cast<std::size_t>(choice.chosen[0][0])]));
}

Episode PlaceEnv::execute(const Scene& scene, const Action& action) const {
  Episode episode;
  if (action.waypoints.size() != 2) {
    episode.outcome = "a place action has 2 waypoints (pick, place), got " + std::to_string(action.waypoints.size());
    return episode;
  }
  const auto& settings = scenario_.settings.sim;
  sim::World world(catalog_, settings);
  world.add_scene(scene);
  const int held = static_cast<int>(scene.find_role("held") - scene.objects.data());
  // the robot holds the object from the start: take it where it waits, whatever the action's pick says
  const Eigen::Vector2d grasp = grasp_point(catalog_.type(scene.objects[held].type), scene.objects[held].pose);
  const PlanarPose take{grasp.x(), grasp.y(), yaw_of(scene.objects[held].pose.orientation)};
  sim::Suction suction(world, take.x, take.y, take.yaw);
  sim::PickPlaceResult result = suction.pick_and_place(take, action.waypoints[1]);
  episode.trajectory = std::move(result.trajectory);
  for (int i = 0; i < world.body_count(); ++i) episode.final_poses.push_back(world.pose(i));

  auto fail = [&](std::string why) {
    episode.outcome = result.outcome == "ok" ? why : result.outcome + "; " + why;
    return episode;
  };
  if (result.grasped != held) return fail("the held object was not held");
  const Eigen::Vector2d at = episode.final_poses[held].position.head<2>();
  // twice the settling threshold, as pick judges: bodies settle to rest_speed, judging allows for jitter
  const double speed = world.linear_velocity(held).norm();
  if (speed > 2.0 * settings.rest_speed) return fail("the held object is still moving (" + fixed3(speed) + " m/s)");

  // on or in: in contact with the target, by the solver's contacts or, for a resting contact that jitters
  // just apart, a direct test within 3 mm (neither alone catches every case: a tilted mug, a fruit in a bowl)
  constexpr double kResting = 0.003;
  const std::vector<int> contacts = world.contacts_of(held);
  auto rests_on = [&](int body) {
    return std::find(contacts.begin(), contacts.end(), body) != contacts.end() || world.touching(held, body, kResting);
  };
  double nearest = 1e9;
  const ObjectSpec* near_but_off = nullptr;
  for (int t : with_role(scene, "target")) {
    const double d = (episode.final_poses[t].position.head<2>() - at).norm();
    nearest = std::min(nearest, d);
    const bool on = rests_on(t);
    if (d <= scenario_.success_radius && on) {
      episode.success = true;
      episode.outcome = "ok";
      return episode;
    }
    if (d <= scenario_.success_radius && !near_but_off) near_but_off = &scene.objects[t];
  }
  if (near_but_off)
    return fail("the held object is near the " + near_but_off->texture + " " + near_but_off->type +
                " but does not rest on or in it");
  for (int o : with_role(scene, "other"))
    if (rests_on(o))
      return fail("the held object was put on the " + scene.objects[o].texture + " " + scene.objects[o].type +
                  ", which the preference does not allow");
  return fail("the held object ended " + fixed3(nearest) + " m from the nearest allowed target (allowed " +
              fixed3(scenario_.success_radius) + " m)");
}

std::string PlaceEnv::success_rule() const {
  return "the held object rests on or in an allowed target, within " + fixed3(scenario_.success_radius) +
         " m of its centre";
}

}  // namespace plga::envs
