// momav render GEOMETRY...: headless 3D render of airframes (OSMesa) to PNG.
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "render/airframe_render.hpp"

namespace momav::cli {
using namespace momav::core;
namespace {

struct Args {
  std::vector<std::string> geometries;
  std::string output;
  std::string out = "results";
  std::string size = "600x600";
  std::string arm_angles;
  std::string orientation;
  std::string view = "30,22";
  int supersample = 3;
  bool transparent = false;
  bool no_key = false, no_axes = false;
  bool json = false;
};

// "WxH" -> (W, H), each 8..8192.
std::pair<int, int> parse_size(const std::string& s) {
  const auto x = s.find_first_of("xX");
  auto bad = [&] { return InputError("", "--size", "expected WxH in pixels (each 8..8192), got '" + s + "'"); };
  if (x == std::string::npos) throw bad();
  char* end = nullptr;
  const std::string ws = s.substr(0, x), hs = s.substr(x + 1);
  const long w = std::strtol(ws.c_str(), &end, 10);
  if (ws.empty() || *end) throw bad();
  const long h = std::strtol(hs.c_str(), &end, 10);
  if (hs.empty() || *end) throw bad();
  if (w < 8 || h < 8 || w > 8192 || h > 8192) throw bad();
  return {int(w), int(h)};
}

void run(const Args& a) {
  render::RenderOptions opt;
  std::tie(opt.width, opt.height) = parse_size(a.size);
  if (a.supersample < 1 || a.supersample > 4) throw InputError("", "--supersample", "must be 1..4");
  opt.supersample = a.supersample;
  opt.transparent = a.transparent;
  opt.body_axes = !a.no_axes;
  const auto view = parse_numbers(a.view, 2, "--view");
  opt.azimuth_deg = view[0];
  opt.elevation_deg = view[1];
  if (!a.orientation.empty()) opt.orientation_deg = parse_vec3(a.orientation, "--orientation");
  if (!a.arm_angles.empty()) {
    const std::size_t n = std::size_t(std::count(a.arm_angles.begin(), a.arm_angles.end(), ',')) + 1;
    for (double d : parse_numbers(a.arm_angles, n, "--arm-angles")) opt.arm_angles_rad.push_back(deg2rad(d));
  }
  if (!a.output.empty() && a.geometries.size() != 1)
    throw InputError("", "--output", "needs exactly one geometry (use --out DIR for several)");
  if (!a.arm_angles.empty() && a.geometries.size() != 1)
    throw InputError("", "--arm-angles", "needs exactly one geometry");
  std::vector<Airframe> frames;
  for (const auto& g : a.geometries) frames.push_back(load_airframe(io::resolve_data_file(g, "geometries", ".yaml")));
  std::vector<std::string> paths;
  for (const auto& f : frames) {
    std::string path = a.output;
    if (path.empty()) {
      io::ensure_directory(a.out);
      path = (std::filesystem::path(a.out) / ("render_" + f.name + ".png")).string();
    } else if (std::filesystem::path(path).extension() != ".png") {
      throw InputError("", "--output", "'" + path + "': renders are PNG files (.png)");
    } else if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) {
      io::ensure_directory(dir.string());
    }
    render::RgbaImage img = render::render_airframe(f, opt);
    if (!a.no_key) render::draw_render_key(img, f, opt.body_axes);
    io::throw_if_interrupted();
    render::write_png(img, path);
    paths.push_back(path);
    if (!a.json) std::cout << "wrote " << path << "\n";
  }
  if (a.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (std::size_t k = 0; k < frames.size(); ++k)
      arr.push_back({{"geometry", frames[k].name}, {"file", frames[k].source_file}, {"png", paths[k]},
                     {"width", opt.width}, {"height", opt.height}});
    print_json(arr);
  }
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "render", "headless 3D render of airframes (OSMesa): body, arms, propeller discs colored by spin, thrust arrows, body axes and a key");
  c->add_option("geometry,--airframe", args->geometries, "airframe files (or names in geometries/); also --airframe NAME")->required();
  c->add_option("-o,--output", args->output, "PNG file (one geometry); default <out>/render_<name>.png");
  c->add_option("--out", args->out, "directory for the PNGs")->capture_default_str();
  c->add_option("--size", args->size, "image size WxH in pixels")->capture_default_str();
  c->add_option("--arm-angles", args->arm_angles,
                "rotating arms' angles a_i in degrees, one per rotating arm (default: hover allocation at --orientation)");
  c->add_option("--orientation", args->orientation,
                "body orientation roll,pitch,yaw in degrees (R = Rz Ry Rx); arms at its hover allocation");
  c->add_option("--view", args->view, "camera azimuth,elevation in degrees (world frame)")->capture_default_str();
  c->add_option("--supersample", args->supersample, "anti-aliasing: render N x larger and average (1..4)")
      ->capture_default_str();
  c->add_flag("--transparent", args->transparent, "transparent background instead of white");
  c->add_flag("--no-key", args->no_key, "no key (spin colors, thrust arrow, body axes) in the corner");
  c->add_flag("--no-axes", args->no_axes, "no body x, y, z axes (red, green, dark blue) from the centre");
  c->add_flag("--json", args->json, "print the written files as JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
