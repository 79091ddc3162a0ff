// plga-bench catalog --out DIR: every object type and every texture as the camera sees them, for people to
// check at a glance (types.png, textures.png).
#include <iostream>

#include <opencv2/imgproc.hpp>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "render/sheets.hpp"

namespace plga::cli {
namespace {

// one object alone at the centre of the table, cropped to a square around it and scaled up
cv::Mat portrait(render::Renderer& renderer, const std::string& type, const std::string& texture, int scale) {
  Scene scene;
  ObjectSpec o;
  o.id = 1;
  o.type = type;
  o.texture = texture;
  o.pose.position = {0.5, 0.0, 0.0};
  scene.objects.push_back(o);
  const render::Frame frame = renderer.render(scene);
  const Eigen::Vector2d c = renderer.camera().pixel_of(0.5, 0.0);
  const int half = 32;
  const cv::Rect crop(int(c.x()) - half, int(c.y()) - half, 2 * half, 2 * half);
  cv::Mat out;
  cv::resize(frame.rgb(crop), out, cv::Size(), scale, scale, cv::INTER_NEAREST);
  return out;
}

}  // namespace

int catalog_command(const std::vector<std::string>& argv) {
  const Args args("catalog", argv, {"out"});
  if (!args.positional().empty()) throw UserError("catalog: takes no positional arguments, only --out DIR");
  const std::filesystem::path out = args.require("out");
  ensure_output_dir(out);
  std::filesystem::remove(out / "config.json");  // written last: its presence marks a complete output
  const Catalog& catalog = Catalog::standard();
  render::Renderer renderer(catalog, RenderSettings{}, Workspace{});

  std::vector<cv::Mat> tiles;
  std::vector<std::string> captions;
  for (const auto& t : catalog.types()) {
    tiles.push_back(portrait(renderer, t.name, "gray", 3));
    captions.push_back(t.name);
  }
  render::write_png(out / "types.png", render::contact_sheet(tiles, captions, 8));

  // textures as the camera sees them (1 px = 3.9 mm), enlarged, on a 10 cm cloth
  tiles.clear();
  captions.clear();
  for (const auto& t : catalog.textures()) {
    tiles.push_back(portrait(renderer, "drying cloth", t.name, 3));
    captions.push_back(t.name);
  }
  render::write_png(out / "textures.png", render::contact_sheet(tiles, captions, 8));
  write_json_atomic(out / "config.json", {{"command", "catalog"},
                                          {"catalog", file_identity(catalog.file())},
                                          {"render", to_json(Settings{})["render"]},
                                          {"renderer", renderer.gl_description()},
                                          {"build", build_info()}});
  std::cout << "catalog: " << catalog.types().size() << " types, " << catalog.textures().size() << " textures -> "
            << out.string() << " (" << renderer.gl_description() << ")\n";
  return 0;
}

}  // namespace plga::cli
