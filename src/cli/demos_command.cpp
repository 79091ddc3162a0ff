// plga-bench demos SCENARIO [--seed N] --out DIR
#include <iostream>
#include <sstream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "core/io.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "render/image_io.hpp"
#include "render/sheets.hpp"

namespace plga::cli {

int demos_command(const std::vector<std::string>& argv) {
  const Args args("demos", argv, {"seed", "out", "participant"});
  const Catalog& catalog = Catalog::standard();
  const Scenario scenario = load_scenario(args.one_positional("scenario file"), args);
  const auto env = envs::make_env(scenario, catalog);
  const std::uint64_t seed = args.get_u64("seed", 0);
  const std::filesystem::path out = args.require("out");
  ensure_output_dir(out);
  std::filesystem::remove(out / "config.json");  // written last again: a killed rerun must not look complete

  const std::vector<Demo> demos = envs::make_demos(scenario, *env, seed);

  render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);
  std::string records;
  std::vector<cv::Mat> tiles;
  std::vector<std::string> captions;
  int succeeded = 0;
  for (const Demo& d : demos) {
    records += to_json(d).dump() + "\n";
    const render::Frame frame = renderer.render(d.scene);
    tiles.push_back(render::draw_action(frame.rgb, renderer.camera(), d.action, &d.trajectory, 2));
    std::ostringstream caption;  // not "#" + to_string(): GCC 12 warns falsely on it (-Wrestrict, PR 105329)
    caption << "#" << d.index << " " << d.scene.context << (d.success ? "  ok" : "  FAILED");
    captions.push_back(caption.str());
    succeeded += d.success;
    if (!d.success) std::cerr << "demo " << d.index << " failed: " << d.outcome << "\n";
  }
  write_file_atomic(out / "demos.jsonl", records);
  render::write_png(
      out / "contact_sheet.png",
      render::contact_sheet(tiles, captions, scenario.demos_per_context > 5 ? 5 : scenario.demos_per_context));
  write_json_atomic(out / "config.json", output_context("demos", scenario, seed, renderer.gl_description()));

  std::cout << "demos of '" << scenario.name << "' seed " << seed << ": " << succeeded << "/" << demos.size()
            << " succeeded under the physical success rule -> " << out.string() << "\n";
  return 0;
}

}  // namespace plga::cli
