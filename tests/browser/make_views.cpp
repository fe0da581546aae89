// The view browser test's second fixture: synthesized runs whose obstacles are every shape the
// page draws (a moving sphere, a turned box, a capsule, a cylinder, a plane), spatial and
// planar, written as view.html with the real viewer bundle, so that the browser runs every
// shape's code path; and a short Panda run (an arm from a file) whose summary.json is given
// those shapes and a repulsion range afterwards, so that its page draws the closest-point pairs
// of the link shapes (the arm did not see them: the scene is the view's, not the run's).
//
//   impnav_view_fixture OUT_DIR VIEWER_JS
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "impnav/io/run.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/report/view.hpp"
#include "report/synth.hpp"

namespace {

namespace fs = std::filesystem;

void setObstacles(const fs::path& dir, const char* obstacles, double range = -1.0) {
  std::ifstream in(dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json s = nlohmann::json::parse(text.str());
  s["obstacles"] = nlohmann::json::parse(obstacles);
  if (range >= 0.0) s["controller"]["repulsion"] = {{"range", range}};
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
    impnav::RunOptions ro;
    ro.plots = false;
    const fs::path chain = impnav::runScenario(impnav::parseScenario(R"yaml(
name: shapes_panda
robot: {model: panda}
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
target: [0.45, 0.15, 0.40]
controller:
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
simulation: {dt: 0.002, duration: 2.0}
)yaml", "shapes_panda.yaml"), out, ro).dir;
    setObstacles(chain, R"([
      {"center": [0.15, 0.25, 0.75], "radius": 0.05, "velocity": [0.0, -0.03, 0.0]},
      {"shape": "box", "center": [0.45, 0.32, 0.2], "size": [0.1, 0.1, 0.4],
       "orientation": {"rpy": [0, 0, 0.4]}},
      {"shape": "capsule", "from": [0.2, -0.3, 0.3], "to": [0.4, -0.3, 0.6], "radius": 0.04},
      {"shape": "cylinder", "center": [-0.4, 0.1, 0.3], "axis": [0, 0, 1], "height": 0.6,
       "radius": 0.05}
    ])", 0.12);
    for (const fs::path& dir : {spatial, planar, chain}) {
      const impnav::ViewResult r = impnav::writeView(dir, options);
      std::printf("wrote %s (%zu frames)\n", r.file.c_str(), r.frames);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "impnav_view_fixture: %s\n", e.what());
    return 1;
  }
}
