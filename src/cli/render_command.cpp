// plga-bench render SCENARIO [--seed N] [--context NAME] [--features type:texture,...] --out DIR
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "core/rng.hpp"
#include "envs/layout.hpp"
#include "envs/registry.hpp"
#include "perception/captioner.hpp"
#include "perception/mask.hpp"
#include "render/image_io.hpp"

namespace plga::cli {

nlohmann::json file_identity(const std::filesystem::path& file) {
  return {{"file", file.filename().string()}, {"sha256", file_sha256(file)}};
}

nlohmann::json output_context(const std::string& command, const Scenario& scenario, std::uint64_t seed,
                              const std::string& renderer) {
  return {{"command", command},
          {"seed", seed},
          {"scenario", to_json(scenario)},
          {"catalog", file_identity(Catalog::standard().file())},
          {"scenario_sha256", file_sha256(scenario.file)},
          {"renderer", renderer},
          {"build", build_info()}};
}

FeatureSet parse_features(const std::string& text, const Catalog& catalog) {
  FeatureSet out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t colon = item.find(':');
    if (colon == std::string::npos)
      throw UserError("--features: '" + item + "' is not of the form type:texture (e.g. tomato:red)");
    const std::string type = item.substr(0, colon), texture = item.substr(colon + 1);
    catalog.type(type);  // UserErrors naming the allowed names
    catalog.texture(texture);
    out.push_back({type, texture});
    start = comma + 1;
  }
  return normalized(out);
}

int render_command(const std::vector<std::string>& argv) {
  const Args args("render", argv, {"seed", "context", "features", "out", "participant"});
  const Catalog& catalog = Catalog::standard();
  const Scenario scenario = load_scenario(args.one_positional("scenario file"), args);
  const auto env = envs::make_env(scenario, catalog);
  const std::uint64_t seed = args.get_u64("seed", 0);
  const ContextSpec& context = scenario.context(args.get("context").value_or(scenario.train.front().name));
  const std::filesystem::path out = args.require("out");
  const FeatureSet chosen = args.get("features") ? parse_features(*args.get("features"), catalog) : FeatureSet{};
  ensure_output_dir(out);
  std::filesystem::remove(out / "config.json");  // written last again: a killed rerun must not look complete

  Rng rng = Rng(seed).fork("scene");
  Rng feature_rng = rng.fork("features");
  const Scene scene =
      envs::sample_scene(scenario, context, feature_rng, rng, "seed " + std::to_string(seed) + " (plga-bench render)");
  render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);
  const render::Frame frame = renderer.render(scene);
  const perception::SceneCaption caption = perception::caption(frame.segmentation, scene, renderer.camera());

  // without --features: the ground-truth relevant features present in the scene
  FeatureSet features = chosen;
  if (!args.get("features"))
    for (const auto& f : caption.features())
      if (scenario.relevant.matches(f.type, f.texture)) features.push_back(f);
  const perception::Mask mask = perception::instantiate(frame.segmentation, scene, features);

  render::write_png(out / "rgb.png", frame.rgb);
  render::write_png(out / "segmentation.png", frame.segmentation);
  render::write_png(out / "segmentation_view.png", render::colorize_segmentation(frame.segmentation));
  render::write_png(out / "mask.png", mask.full);
  render::write_png(out / "mask_36x72.png", mask.small);
  nlohmann::json mask_features = nlohmann::json::array();
  for (const auto& f : normalized(features)) mask_features.push_back({f.type, f.texture});
  write_json_atomic(out / "caption.json", perception::to_json(caption));
  write_json_atomic(out / "scene.json", {{"scene", to_json(scene)}, {"mask_features", mask_features}});
  // written last: its presence marks a complete output directory
  write_json_atomic(out / "config.json", output_context("render", scenario, seed, renderer.gl_description()));

  std::cout << "rendered '" << scenario.name << "' context '" << context.name << "' seed " << seed << ": "
            << caption.objects.size() << " objects, mask of " << mask_features.size() << " feature(s) -> "
            << out.string() << "\n";
  return 0;
}

}  // namespace plga::cli
