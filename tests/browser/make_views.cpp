// The view browser test's second fixture: synthesized runs whose obstacles are every shape the
// page draws (a moving sphere, a turned box, a capsule, a cylinder, a plane), spatial and
// planar, written as view.html with the real viewer bundle, so that the browser runs every
// shape's code path.
//
//   impnav_view_fixture OUT_DIR VIEWER_JS
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "impnav/report/view.hpp"
#include "report/synth.hpp"

namespace {

namespace fs = std::filesystem;

void setObstacles(const fs::path& dir, const char* obstacles) {
  std::ifstream in(dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json s = nlohmann::json::parse(text.str());
  s["obstacles"] = nlohmann::json::parse(obstacles);
  std::ofstream(dir / "summary.json", std::ios::trunc) << s.dump(2);
}

}  // namespace

int main(int argc, char** argv) {
  namespace t = impnav::testing;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s OUT_DIR VIEWER_JS\n", argv[0]);
    return 2;
  }
  try {
    const fs::path out = argv[1];
    fs::remove_all(out);
    impnav::ViewOptions options;
    options.viewer_script = argv[2];

    const fs::path spatial = out / "shapes_spatial";
    t::writeSynthRun(spatial, t::spatialAroundSphere("shapes_spatial"));
    setObstacles(spatial, R"([
      {"center": [0.4, 0.0, 0.25], "radius": 0.05, "velocity": [0.0, 0.01, 0.0]},
      {"shape": "box", "center": [0.45, 0.2, 0.05], "size": [0.1, 0.06, 0.1],
       "orientation": {"rpy": [0, 0, 0.5]}},
      {"shape": "capsule", "from": [0.2, -0.2, 0.1], "to": [0.3, -0.2, 0.3], "radius": 0.03},
      {"shape": "cylinder", "center": [0.6, -0.1, 0.1], "axis": [0, 0, 1], "height": 0.2,
       "radius": 0.03},
      {"shape": "plane", "point": [0, 0, -0.01], "normal": [0, 0, 1]}
    ])");
    const fs::path planar = out / "shapes_planar";
    t::writeSynthRun(planar, t::planarAroundCircle("shapes_planar"));
    setObstacles(planar, R"([
      {"center": [0.35, -0.02], "radius": 0.05, "velocity": [0.0, -0.005]},
      {"shape": "box", "center": [0.1, 0.35, 0.0], "size": [0.05, 0.08, 0.01]}
    ])");
    for (const fs::path& dir : {spatial, planar}) {
      const impnav::ViewResult r = impnav::writeView(dir, options);
      std::printf("wrote %s (%zu frames)\n", r.file.c_str(), r.frames);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "impnav_view_fixture: %s\n", e.what());
    return 1;
  }
}
