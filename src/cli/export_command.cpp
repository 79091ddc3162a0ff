// plga-bench export SCENARIO [--seed N] [--participant P] [--features relevant|language|all] --format hdf5 --out FILE
// The demonstrations in the layout robomimic and LIBERO users load: data/demo_i/{obs/{rgb,segmentation,mask},
// actions, rewards, dones}, one step each (an episode is one action), with the scenario's config and its
// SHA-256 as attributes. Object times are not tracked, so a seed gives the same bytes.
#include <hdf5.h>

#include <unistd.h>
#include <iostream>

#include "abstraction/relevance.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "perception/mask.hpp"
#include "perception/observe.hpp"

namespace plga::cli {
namespace {

// what the HDF5 library refused (its own error stack is switched off)
struct Hdf5Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Hdf5Error("cannot write " + what);
}

// an HDF5 handle closed by its own close function (H5Fclose, H5Gclose, ...)
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t), const std::string& what) : id_(id), close_(closer) {
    if (id_ < 0) throw Hdf5Error("cannot create " + what);
  }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  /// Close now and check (a file's last writes happen here).
  void close(const std::string& what) {
    const herr_t status = close_(id_);
    id_ = -1;
    check(status, what);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// creation properties without modification times: the same data, the same bytes
Handle untimed(hid_t kind) {
  Handle p(H5Pcreate(kind), H5Pclose, "a property list");
  check(H5Pset_obj_track_times(p, false), "creation properties");
  return p;
}

Handle group(hid_t parent, const std::string& name) {
  const Handle gcpl = untimed(H5P_GROUP_CREATE);
  return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose, "group " + name);
}

void dataset(hid_t parent, const std::string& name, hid_t type, const std::vector<hsize_t>& shape, const void* data) {
  const Handle space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose, "a dataspace");
  const Handle dcpl = untimed(H5P_DATASET_CREATE);
  const Handle set(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
                   "dataset " + name);
  check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "dataset " + name);
}

void attribute(hid_t object, const std::string& name, const std::string& value) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "a string type");
  // variable-length UTF-8, as h5py writes a str (and reads one back as str, not bytes)
  check(H5Tset_size(type, H5T_VARIABLE), "attribute " + name);
  check(H5Tset_cset(type, H5T_CSET_UTF8), "attribute " + name);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "a dataspace");
  const Handle a(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                 "attribute " + name);
  const char* text = value.c_str();
  check(H5Awrite(a, type, &text), "attribute " + name);
}

void attribute(hid_t object, const std::string& name, long long value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "a dataspace");
  const Handle a(H5Acreate2(object, name.c_str(), H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                 "attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_LLONG, &value), "attribute " + name);
}

std::vector<std::uint8_t> bytes_of(const cv::Mat& m) {
  const cv::Mat c = m.isContinuous() ? m : m.clone();
  return {c.data, c.data + c.total() * c.elemSize()};
}

RelevantFeatures features_named(const std::string& name, const Scenario& scenario) {
  if (name == "relevant") return scenario.relevant;
  if (name == "language") return scenario.language_relevant;
  if (name == "all") return RelevantFeatures{Catalog::standard().type_names(), {}, true};
  throw UserError("export: flag --features: '" + name + "' is not known; allowed: relevant, language, all");
}

}  // namespace

// Flags, the demonstrations and the HDF5 file's groups in the order the file is written; kept together so
// the HDF5 handles' lifetimes are visible in one place.
int export_command(const std::vector<std::string>& argv) {
  const Args args("export", argv, {"seed", "participant", "features", "format", "out"});
  const Catalog& catalog = Catalog::standard();
  const Scenario scenario = load_scenario(args.one_positional("scenario file"), args);
  const std::uint64_t seed = args.get_u64("seed", 0);
  const std::string format = args.require("format");
  if (format != "hdf5") throw UserError("export: flag --format: '" + format + "' is not known; allowed: hdf5");
  const std::string features_name = args.get("features").value_or("relevant");
  const RelevantFeatures relevant = features_named(features_name, scenario);
  const std::filesystem::path out = args.require("out");
  constexpr std::string_view allowed = "a file name (the HDF5 file to write) in an existing directory";
  if (out.has_parent_path() &&
      !std::filesystem::is_directory(path_status(out.parent_path(), "export: flag --out: directory", allowed)))
    throw UserError("export: flag --out: directory '" + out.parent_path().string() + "' does not exist");
  if (std::filesystem::is_directory(path_status(out, "export: flag --out", allowed)))
    throw UserError("export: flag --out: '" + out.string() + "' is a directory; give a file name");

  const auto env = envs::make_env(scenario, catalog);
  const std::vector<Demo> demos = envs::make_demos(scenario, *env, seed);
  render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);
  const auto& camera = renderer.camera();
  const hsize_t rows = static_cast<hsize_t>(camera.height), cols = static_cast<hsize_t>(camera.width);

  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions with our words, not a stack dump
  const std::filesystem::path temporary = out.string() + ".tmp" + std::to_string(::getpid());
  const nlohmann::json config = output_context("export", scenario, seed, renderer.gl_description());
  const nlohmann::json scenario_json = to_json(scenario);
  int succeeded = 0;
  try {
    const Handle fcpl = untimed(H5P_FILE_CREATE);
    Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), H5Fclose, temporary.string());
    {  // every group and dataset closed before the file, whose close is checked
      const Handle data = group(file, "data");
      attribute(data, "total", static_cast<long long>(demos.size()));
      attribute(data, "env_args",
                nlohmann::json{{"env_name", scenario.name},
                               {"type", "plga-bench"},
                               {"env_kwargs", {{"seed", seed}, {"participant", scenario.participant}}}}
                    .dump());
      attribute(data, "config", scenario_json.dump());
      attribute(data, "config_sha256", sha256_hex(scenario_json.dump()));
      attribute(data, "command", scenario.command);
      attribute(data, "features", abstraction::to_json(relevant).dump());
      attribute(data, "build", config["build"].dump());
      for (std::size_t i = 0; i < demos.size(); ++i) {
        const Demo& d = demos[i];
        const perception::Observation o = perception::observe(renderer, d.scene, scenario.settings.workspace);
        const Handle demo = group(data, "demo_" + std::to_string(i));
        attribute(demo, "num_samples", 1);
        attribute(demo, "context", d.scene.context);
        attribute(demo, "scene", to_json(d.scene).dump());
        attribute(demo, "outcome", d.outcome);
        const Handle obs = group(demo, "obs");
        dataset(obs, "rgb", H5T_NATIVE_UINT8, {1, rows, cols, 3}, bytes_of(o.rgb).data());
        dataset(obs, "segmentation", H5T_NATIVE_UINT8, {1, rows, cols}, bytes_of(o.segmentation).data());
        const cv::Mat mask =
            perception::instantiate(o.segmentation, d.scene, abstraction::keep(o.caption.features(), relevant)).small;
        dataset(obs, "mask", H5T_NATIVE_UINT8, {1, hsize_t(perception::kMaskRows), hsize_t(perception::kMaskCols)},
                bytes_of(mask).data());
        const std::vector<float> action = env->encode(d.action);
        dataset(demo, "actions", H5T_NATIVE_FLOAT, {1, action.size()}, action.data());
        const double reward = d.success ? 1.0 : 0.0;
        const std::uint8_t done = 1;
        dataset(demo, "rewards", H5T_NATIVE_DOUBLE, {1}, &reward);
        dataset(demo, "dones", H5T_NATIVE_UINT8, {1}, &done);
        succeeded += d.success;
      }
    }
    file.close(temporary.string());
  } catch (const Hdf5Error& e) {
    std::filesystem::remove(temporary);
    throw UserError("export: cannot write '" + out.string() + "': HDF5 " + e.what());
  } catch (...) {
    std::filesystem::remove(temporary);
    throw;
  }
  std::error_code renamed;
  std::filesystem::rename(temporary, out, renamed);
  if (renamed) {
    std::filesystem::remove(temporary);
    throw UserError("export: cannot write '" + out.string() + "': " + renamed.message());
  }
  std::cout << "export of '" << scenario.name << "' seed " << seed << ": " << demos.size() << " demonstrations ("
            << succeeded << " succeeded), " << features_name << " masks -> " << out.string() << "\n";
  return 0;
}

}  // namespace plga::cli
