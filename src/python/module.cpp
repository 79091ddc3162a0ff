// plga_bench._core: the C++ suite as a Python module (docs/python.md; the language-model side is in
// language_model.cpp). Scenes, physics, rendering, success rules, demonstrations and the built-in methods
// are the CLI's own code; this file only converts values.
// Python's own conventions (gym-style reset/step, evaluate) live in plga_bench/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstring>
#include <regex>

#include <opencv2/imgproc.hpp>

#include "abstraction/methods.hpp"
#include "abstraction/relevance.hpp"
#include "config/participants.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "harness/experiment.hpp"
#include "harness/external.hpp"
#include "harness/runner.hpp"
#include "perception/mask.hpp"
#include "perception/observe.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace plga::python {

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// a str as UTF-8; UserError for anything else (a lone surrogate cannot be encoded)
std::string text_of(const py::handle& value, const std::string& where) {
  if (!py::isinstance<py::str>(value)) throw UserError(where + " must be a str");
  Py_ssize_t size = 0;
  const char* utf8 = PyUnicode_AsUTF8AndSize(value.ptr(), &size);
  if (!utf8) {
    PyErr_Clear();
    throw UserError(where + " is not valid Unicode (a lone surrogate)");
  }
  return std::string(utf8, static_cast<std::size_t>(size));
}

std::vector<std::string> scenario_names() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(scenarios_dir(), ec))
    if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

Scenario load_scenario(const std::string& name_or_file, const std::string& participant) {
  std::filesystem::path file = name_or_file;
  const bool is_path = name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml");
  if (!is_path) {
    const auto names = scenario_names();
    static const std::regex name_rule("[a-z0-9][a-z0-9-]{0,63}");
    if (!std::regex_match(name_or_file, name_rule) ||
        std::find(names.begin(), names.end(), name_or_file) == names.end())
      throw UserError("scenario '" + name_or_file + "' is not one of " + scenarios_dir().string() +
                      did_you_mean(closest_match(name_or_file, names)) + "; allowed: " + join_allowed(names) +
                      ", or a path to a scenario file");
    file = scenarios_dir() / (name_or_file + ".yaml");
  }
  const Scenario scenario = Scenario::load(file, Catalog::standard());
  if (!scenario.personal && participant.empty()) return scenario;
  return for_participant(scenario, Participants::standard(), participant);
}

namespace {

// ---------------------------------------------------------------------------------------------- values

py::array_t<std::uint8_t> image_array(const cv::Mat& m) {
  PLGA_CHECK(m.type() == CV_8UC3 || m.type() == CV_8UC1, "image of an unexpected OpenCV type");
  std::vector<py::ssize_t> shape = {m.rows, m.cols};
  if (m.channels() == 3) shape.push_back(3);
  py::array_t<std::uint8_t> out(shape);
  const std::size_t row = static_cast<std::size_t>(m.cols) * m.channels();
  for (int y = 0; y < m.rows; ++y) std::memcpy(out.mutable_data(y), m.ptr<std::uint8_t>(y), row);
  return out;
}

// N images of one size stacked into one array (N x H x W [x 3])
py::array_t<std::uint8_t> stack(const std::vector<cv::Mat>& images, int rows, int cols, int channels) {
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(images.size()), rows, cols};
  if (channels == 3) shape.push_back(3);
  py::array_t<std::uint8_t> out(shape);
  const std::size_t size = static_cast<std::size_t>(rows) * cols * channels;
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat m = images[i].isContinuous() ? images[i] : images[i].clone();
    std::memcpy(out.mutable_data(static_cast<py::ssize_t>(i)), m.data, size);
  }
  return out;
}

py::array_t<double> waypoints_array(const Action& a) {
  py::array_t<double> out({static_cast<py::ssize_t>(a.waypoints.size()), py::ssize_t(3)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    const auto k = static_cast<py::ssize_t>(i);
    w(k, 0) = a.waypoints[i].x, w(k, 1) = a.waypoints[i].y, w(k, 2) = a.waypoints[i].yaw;
  }
  return out;
}

py::array_t<double> trajectory_array(const Trajectory& t) {
  py::array_t<double> out({static_cast<py::ssize_t>(t.effector.size()), py::ssize_t(3)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.effector.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = t.effector[i][k];
  return out;
}

std::vector<std::string> string_list(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::str>(value)) return {text_of(value, where)};
  std::vector<std::string> out;
  if (!py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value))
    throw UserError(where + " must be a string or a list of strings");
  for (const auto& item : value) out.push_back(text_of(item, where + " (each)"));
  return out;
}

// ------------------------------------------------------------------------------------------- scenarios

// "relevant" (the preference's ground truth), "language" (the command's), "all" (everything seen), or a
// {"types": [...], "textures": [...] | "all"} dict
RelevantFeatures features_of(const py::object& spec, const Scenario* scenario) {
  if (py::isinstance<py::str>(spec)) {
    const auto s = spec.cast<std::string>();
    if (s == "relevant" && scenario) return scenario->relevant;
    if (s == "language" && scenario) return scenario->language_relevant;
    if (s == "all") return RelevantFeatures{Catalog::standard().type_names(), {}, true};
    throw UserError("features '" + s + "' is not known; allowed: " + (scenario ? "relevant, language, " : "") +
                    "all, or {\"types\": [...], \"textures\": [...]} (as demos() returns them)");
  }
  if (!py::isinstance<py::dict>(spec))
    throw UserError("features must be 'relevant', 'language', 'all' or a dict {\"types\": [...], \"textures\": [...]}");
  const auto d = spec.cast<py::dict>();
  for (const auto& [key, value] : d) {
    const std::string k = text_of(key, "features: a key");
    if (k != "types" && k != "textures")
      throw UserError("features: key '" + k + "' is not known; allowed: types, textures");
  }
  if (!d.contains("types")) throw UserError("features: 'types' is missing (a list of catalog types)");
  RelevantFeatures f;
  f.types = string_list(d["types"], "features: 'types'");
  const auto textures =
      d.contains("textures") ? string_list(d["textures"], "features: 'textures'") : std::vector<std::string>{"all"};
  if (textures == std::vector<std::string>{"all"})
    f.all_textures = true;
  else
    f.textures = textures;
  const Catalog& catalog = Catalog::standard();
  for (const auto& t : f.types)
    if (!catalog.has_type(t))
      throw UserError("features: type '" + t + "' is not in the catalog" +
                      did_you_mean(closest_match(t, catalog.type_names())));
  for (const auto& t : f.textures)
    if (!catalog.has_texture(t))
      throw UserError("features: texture '" + t + "' is not in the catalog" +
                      did_you_mean(closest_match(t, catalog.texture_names())));
  return f;
}

// an int (or numpy integer) that is not a bool and fits 64 bits
long long index_of(const py::handle& item, const std::string& where) {
  if (py::isinstance<py::bool_>(item) || !py::hasattr(item, "__index__"))
    throw UserError(where + " must be an int, got " + std::string(py::str(py::type::of(item).attr("__name__"))));
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(item.ptr()));
  if (!index) {  // an __index__ that raises (a numpy array, a float tensor)
    PyErr_Clear();
    throw UserError(where + " must be an int, got " + std::string(py::str(py::type::of(item).attr("__name__"))));
  }
  int overflow = 0;
  const long long k = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
  if (overflow) throw UserError(where + ": " + std::string(py::str(index)) + " is out of range");
  return k;
}

// ------------------------------------------------------------------------------------ masks of an obs

cv::Mat segmentation_of(const py::handle& array) {
  if (!py::isinstance<py::array_t<std::uint8_t>>(array))
    throw UserError("segmentation must be a 2-D uint8 array (obs[\"segmentation\"]), at most 4096 x 4096");
  const auto a = py::array_t<std::uint8_t, py::array::c_style>::ensure(array);  // a contiguous copy if strided
  if (!a || a.ndim() != 2 || a.shape(0) < 1 || a.shape(1) < 1 || a.shape(0) > 4096 || a.shape(1) > 4096)
    throw UserError("segmentation must be a 2-D uint8 array (obs[\"segmentation\"]), at most 4096 x 4096");
  cv::Mat m(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC1);
  std::memcpy(m.data, a.data(), static_cast<std::size_t>(a.size()));
  return m;
}

// obs["caption"] read back: id, type and texture of each entry
std::vector<ObjectSpec> caption_objects(const py::handle& caption) {
  if (!py::isinstance<py::list>(caption)) throw UserError("caption must be a list of dicts (obs[\"caption\"])");
  std::vector<ObjectSpec> out;
  for (const auto& entry : caption) {
    if (!py::isinstance<py::dict>(entry) || !entry.contains("id") || !entry.contains("type") ||
        !entry.contains("texture"))
      throw UserError("caption: every entry is a dict with id, type and texture (obs[\"caption\"])");
    const long long id = index_of(entry["id"], "caption: 'id'");
    if (id < 1 || id > 255) throw UserError("caption: an id is out of range; allowed: 1..255 (obs[\"caption\"])");
    ObjectSpec o;
    o.id = static_cast<int>(id);
    o.type = text_of(entry["type"], "caption: 'type'");
    o.texture = text_of(entry["texture"], "caption: 'texture'");
    out.push_back(o);
  }
  return out;
}

// the 36 x 72 mask of an observation for a feature set, exactly as the built-in methods compute it
py::array_t<std::uint8_t> mask_of_obs(const py::dict& obs, const py::object& features) {
  if (!obs.contains("segmentation") || !obs.contains("caption"))
    throw UserError("mask: obs needs 'segmentation' and 'caption'");
  const RelevantFeatures relevant = features_of(features, nullptr);
  std::vector<int> wanted;
  for (const auto& o : caption_objects(obs["caption"]))
    if (relevant.matches(o.type, o.texture)) wanted.push_back(o.id);
  return image_array(perception::instantiate_ids(segmentation_of(obs["segmentation"]), wanted).small);
}

// per thing of obs["things"], its 36 x 72 silhouette (things x 36 x 72)
py::array_t<std::uint8_t> thing_masks(const py::dict& obs) {
  if (!obs.contains("segmentation") || !obs.contains("things"))
    throw UserError("thing_masks: obs needs 'segmentation' and 'things'");
  const cv::Mat segmentation = segmentation_of(obs["segmentation"]);
  std::vector<cv::Mat> masks;
  const py::object things = obs["things"];
  if (!py::isinstance<py::list>(things))
    throw UserError("thing_masks: obs['things'] must be a list of lists of object ids");
  for (const auto& thing : things) {
    if (!py::isinstance<py::list>(thing))
      throw UserError("thing_masks: obs['things'] must be a list of lists of object ids");
    std::vector<int> ids;
    for (const auto& id : thing) {
      const long long k = index_of(id, "thing_masks: an object id");
      if (k < 1 || k > 255)
        throw UserError("thing_masks: object id " + std::to_string(k) + " is out of range; allowed: 1..255");
      ids.push_back(static_cast<int>(k));
    }
    masks.push_back(perception::instantiate_ids(segmentation, ids).small);
  }
  return stack(masks, perception::kMaskRows, perception::kMaskCols, 1);
}

// --------------------------------------------------------------------------------------------- the env

// a choice as the choose head's action: {role: thing} for a one-thing role, {role: [things]} otherwise
py::dict choice_dict(const std::vector<envs::ChoiceRole>& roles, const envs::Choice& c) {
  py::dict out;
  for (std::size_t r = 0; r < roles.size(); ++r) {
    if (roles[r].one)
      out[py::str(roles[r].name)] = c.chosen[r].front();
    else
      out[py::str(roles[r].name)] = py::cast(c.chosen[r]);
  }
  return out;
}

py::list caption_list(const perception::SceneCaption& caption) {
  py::list out;
  for (const auto& c : caption.objects)
    out.append(py::dict("id"_a = c.id, "type"_a = c.type, "texture"_a = c.texture, "pixels"_a = c.pixels,
                        "centroid_px"_a = py::make_tuple(c.centroid_px.x(), c.centroid_px.y()),
                        "centroid_world"_a = py::make_tuple(c.centroid_world.x(), c.centroid_world.y())));
  return out;
}

// One scenario's states (a split of one seed) with a renderer: reset renders a state, step executes an
// action on it physically and judges it.
class Env {
 public:
  Env(Scenario scenario, std::uint64_t seed, const std::string& split)
      : scenario_(std::move(scenario)),
        env_(envs::make_env(scenario_, Catalog::standard())),
        seed_(seed),
        split_(split) {
    if (split == "test")
      states_ = envs::test_scenes(scenario_, seed);
    else if (split == "train")
      states_ = envs::demo_scenes(scenario_, seed);
    else if (split == "training_like")
      states_ = envs::training_like_scenes(scenario_, seed);
    else
      throw UserError(
          "split '" + split +
          "' is not known; allowed: test, train (the demonstrations' states), training_like (the ceiling's)");
  }

  Env(const Env&) = delete;  // the family env refers to scenario_
  Env& operator=(const Env&) = delete;

  std::size_t size() const { return states_.size(); }

  py::tuple reset(std::size_t state) {
    if (state >= states_.size())
      throw UserError("state " + std::to_string(state) + " is out of range; allowed: 0.." +
                      std::to_string(states_.size() - 1));
    current_ = state;
    open_ = true;
    const Scene& scene = states_[state];
    return py::make_tuple(observation(scene), py::dict("state"_a = state, "context"_a = scene.context,
                                                       "scene"_a = to_python(to_json(scene)), "split"_a = split_));
  }

  // the choose head's choice ({role: thing or [things]}) or the regress head's vector; UserError if malformed
  py::tuple step(const py::object& action) {
    if (!open_) throw UserError(current_ ? "this episode is over: call reset() first" : "call reset() before step()");
    const Scene& scene = states_[*current_];
    const nlohmann::json answer =
        py::isinstance<py::dict>(action) ? choice_json(action.cast<py::dict>()) : vector_json(action);
    const Action a = harness::ground_answer(*env_, scene, answer, scenario_.family);
    open_ = false;  // a malformed action above leaves the episode open
    const envs::Episode e = env_->execute(scene, a);
    Scene after = scene;
    for (std::size_t i = 0; i < after.objects.size() && i < e.final_poses.size(); ++i)
      after.objects[i].pose = e.final_poses[i];
    // what an answers file keeps of the step (harness/external.hpp): a run executes `answer` again
    nlohmann::json record = {{"context", scene.context},
                             {"answer", answer},
                             {"action", nlohmann::json::array()},
                             {"success", e.success},
                             {"outcome", e.outcome}};
    for (const auto& w : a.waypoints) record["action"].push_back(to_json(w));
    py::dict info("success"_a = e.success, "outcome"_a = e.outcome, "context"_a = scene.context,
                  "waypoints"_a = waypoints_array(a), "trajectory"_a = trajectory_array(e.trajectory),
                  "record"_a = to_python(record));
    return py::make_tuple(observation(after), e.success ? 1.0 : 0.0, true, false, info);
  }

  py::dict oracle_choice() const {
    const Scene& scene = opened();
    return choice_dict(env_->choice_roles(), env_->oracle_choice(scene));
  }

  py::array_t<std::uint8_t> mask(const py::object& features) {
    const Scene& scene = opened();
    const perception::Observation o = perception::observe(renderer(), scene, scenario_.settings.workspace);
    return image_array(
        perception::instantiate(o.segmentation, scene,
                                abstraction::keep(o.caption.features(), features_of(features, &scenario_)))
            .small);
  }

  py::dict spec() const {
    py::list roles;
    for (const auto& r : env_->choice_roles()) roles.append(py::dict("name"_a = r.name, "one"_a = r.one));
    return py::dict("scenario"_a = scenario_.name, "participant"_a = scenario_.participant,
                    "family"_a = scenario_.family, "command"_a = scenario_.command, "seed"_a = seed_,
                    "split"_a = split_, "states"_a = states_.size(), "choice_roles"_a = roles,
                    "action_dim"_a = env_->action_dim(), "success_rule"_a = env_->success_rule(),
                    "config_sha256"_a = harness::scenario_sha256(scenario_));
  }

 private:
  const Scene& opened() const {
    if (!current_) throw UserError("call reset() first");
    return states_[*current_];
  }

  render::Renderer& renderer() {
    if (!renderer_)
      renderer_ = std::make_unique<render::Renderer>(Catalog::standard(), scenario_.settings.render,
                                                     scenario_.settings.workspace);
    return *renderer_;
  }

  py::dict observation(const Scene& scene) {
    const perception::Observation o = perception::observe(renderer(), scene, scenario_.settings.workspace);
    py::list things;
    for (const auto& thing : envs::things(scene)) {
      py::list ids;
      for (int i : thing) ids.append(scene.objects[static_cast<std::size_t>(i)].id);
      things.append(ids);
    }
    return py::dict("rgb"_a = image_array(o.rgb), "segmentation"_a = image_array(o.segmentation),
                    "caption"_a = caption_list(o.caption), "things"_a = things, "command"_a = scenario_.command);
  }

  // the choose head's {role: thing or [things]} as JSON ints; roles and ranges are checked by ground_answer
  static nlohmann::json choice_json(const py::dict& d) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : d) {
      const std::string role = text_of(key, "action: a role");
      const std::string where = "action: role '" + role + "'";
      if (py::isinstance<py::sequence>(value) && !py::isinstance<py::str>(value)) {
        out[role] = nlohmann::json::array();
        for (const auto& item : value) out[role].push_back(index_of(item, where));
      } else {
        out[role] = index_of(value, where);
      }
    }
    return out;
  }

  // the regress head's vector as JSON numbers; its length and values are checked by ground_answer
  nlohmann::json vector_json(const py::object& action) const {
    const std::string expected = std::to_string(env_->action_dim()) + " numbers (regress head)";
    if (!py::isinstance<py::sequence>(action) && !py::hasattr(action, "__array__"))
      throw UserError("action must be a dict {role: thing} (choose head) or " + expected);
    const py::array raw = py::array::ensure(action);  // its shape first: a huge array is refused uncopied
    if (!raw || raw.ndim() != 1 || raw.size() != env_->action_dim())
      throw UserError(harness::regress_length_message(
          env_->action_dim(), raw ? static_cast<std::size_t>(raw.size()) : 0, scenario_.family));
    const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
    if (!values) throw UserError("action: the regress head's vector must hold numbers");
    nlohmann::json out = nlohmann::json::array();
    for (py::ssize_t i = 0; i < values.size(); ++i) out.push_back(values.at(i));
    return out;
  }

  Scenario scenario_;
  std::unique_ptr<envs::Env> env_;
  std::uint64_t seed_;
  std::string split_;
  std::vector<Scene> states_;
  std::unique_ptr<render::Renderer> renderer_;
  std::optional<std::size_t> current_;
  bool open_ = false;
};

// ---------------------------------------------------------------------------------------- experiments

harness::Experiment experiment_of(const std::string& file, const std::string& seeds) {
  harness::ExperimentOverrides overrides;
  if (!seeds.empty()) overrides.seeds = harness::parse_seeds(seeds, "seeds");
  return harness::load_experiment(file, overrides);
}

// an experiment's name and the external methods' work items of a shard ("" for all): id, method, scenario,
// participant, seed, answers file
py::dict external_items(const std::string& file, const std::string& seeds, const std::string& shard) {
  const harness::Experiment x = experiment_of(file, seeds);
  const harness::Shard slice = shard.empty() ? harness::Shard{} : harness::parse_shard(shard);
  py::list items;
  for (const auto& item : x.items())
    if (!item.built_in && slice.has(item))
      items.append(py::dict("id"_a = item.id(), "method"_a = item.method, "scenario"_a = item.scenario,
                            "participant"_a = item.participant, "seed"_a = item.seed,
                            "answers"_a = x.answers_file(item).string()));
  py::list methods;
  for (const auto& m : x.external) methods.append(m.name);
  return py::dict("name"_a = x.name, "methods"_a = methods, "items"_a = items);
}

// the test states of one of an experiment's items, the scenario as the experiment has it
std::unique_ptr<Env> item_env(const std::string& file, const std::string& seeds, const std::string& id) {
  const harness::Experiment x = experiment_of(file, seeds);
  for (const auto& item : x.items())
    if (item.id() == id) return std::make_unique<Env>(x.scenario_for(item), item.seed, "test");
  throw UserError(file + ": no work item '" + id + "'");
}

// ------------------------------------------------------------------------------------- demonstrations

py::dict demos(const std::string& name, std::uint64_t seed, const std::string& participant,
               const py::object& features) {
  const Scenario scenario = load_scenario(name, participant);
  const auto env = envs::make_env(scenario, Catalog::standard());
  const RelevantFeatures relevant = features_of(features, &scenario);
  const std::vector<Demo> all = envs::make_demos(scenario, *env, seed);
  render::Renderer renderer(Catalog::standard(), scenario.settings.render, scenario.settings.workspace);
  std::vector<cv::Mat> rgb, segmentation, masks;
  py::array_t<float> actions({static_cast<py::ssize_t>(all.size()), static_cast<py::ssize_t>(env->action_dim())});
  py::array_t<bool> success(static_cast<py::ssize_t>(all.size()));
  py::list contexts, choices, scenes;
  const auto roles = env->choice_roles();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Demo& d = all[i];
    const perception::Observation o = perception::observe(renderer, d.scene, scenario.settings.workspace);
    rgb.push_back(o.rgb);
    segmentation.push_back(o.segmentation);
    masks.push_back(
        perception::instantiate(o.segmentation, d.scene, abstraction::keep(o.caption.features(), relevant)).small);
    const std::vector<float> v = env->encode(d.action);
    std::copy(v.begin(), v.end(), actions.mutable_data(static_cast<py::ssize_t>(i)));
    success.mutable_at(static_cast<py::ssize_t>(i)) = d.success;
    contexts.append(d.scene.context);
    scenes.append(to_python(to_json(d.scene)));
    choices.append(choice_dict(roles, env->oracle_choice(d.scene)));
  }
  const auto& camera = renderer.camera();
  return py::dict("rgb"_a = stack(rgb, camera.height, camera.width, 3),
                  "segmentation"_a = stack(segmentation, camera.height, camera.width, 1),
                  "masks"_a = stack(masks, perception::kMaskRows, perception::kMaskCols, 1), "actions"_a = actions,
                  "choices"_a = choices, "success"_a = success, "contexts"_a = contexts, "scenes"_a = scenes,
                  "command"_a = scenario.command, "features"_a = to_python(abstraction::to_json(relevant)),
                  "config"_a = to_python(to_json(scenario)), "config_sha256"_a = harness::scenario_sha256(scenario));
}

}  // namespace
}  // namespace plga::python

PYBIND11_MODULE(_core, m) {
  using namespace plga::python;
  m.doc() = "plga-bench's C++ core (see docs/python.md; use the plga_bench package, not this module)";
  static py::exception<plga::UserError> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const plga::UserError& e) {
      error(e.what());
    }
  });
  m.def("scenario_names", &scenario_names, "The scenarios of scenarios/, by name.");
  py::class_<Env>(m, "Env")
      .def(py::init([](const std::string& scenario, std::uint64_t seed, const std::string& participant,
                       const std::string& split) {
             return std::make_unique<Env>(load_scenario(scenario, participant), seed, split);
           }),
           "scenario"_a, "seed"_a, "participant"_a, "split"_a)
      .def("__len__", &Env::size)
      .def("reset", &Env::reset, "state"_a)
      .def("step", &Env::step, "action"_a)
      .def("oracle_choice", &Env::oracle_choice)
      .def("mask", &Env::mask, "features"_a)
      .def("spec", &Env::spec);
  m.def("external_items", &external_items, "experiment"_a, "seeds"_a, "shard"_a);
  m.def("item_env", &item_env, "experiment"_a, "seeds"_a, "id"_a);
  m.def("mask", &mask_of_obs, "obs"_a, "features"_a);
  m.def("thing_masks", &thing_masks, "obs"_a);
  m.def("demos", &demos, "scenario"_a, "seed"_a, "participant"_a, "features"_a);
  m.def("train_eval", &train_eval, "scenario"_a, "method"_a, "seed"_a, "participant"_a, "lm"_a, "head"_a, "epochs"_a,
        "cache"_a);
  m.def("version", [] { return to_python(plga::build_info()); });
  m.def("method_names", &plga::abstraction::method_names, "The built-in methods, as experiment files name them.");
}
