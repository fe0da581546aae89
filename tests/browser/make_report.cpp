// The browser test's fixture: synthesizes run directories of every kind the report shows (a
// planar run around an obstacle, a spatial run around a sphere, a moving target, a run that
// stopped on an error, a run that never ran, overlays of planar and spatial runs), draws their
// pictures and writes OUT/report/index.html with the report generator.
//
//   impnav_report_fixture OUT
#include <cstdio>
#include <exception>
#include <fstream>

#include "impnav/report/report.hpp"
#include "report/synth.hpp"

namespace {

const char* kManifest = R"yaml(
title: "impnav report (browser test fixture, synthesized runs)"
figures:
  - id: planar_obstacle
    figures: "4.2.2–4.2.3"
    title: "2-DOF arm goes around a circular obstacle"
    caption: "planar2; K = 4, B = 4, R = 0.1 m, Ko = 500, Bo = 20"
    claim: "Goes around the obstacle, never touches it, reaches the target."
    runs: [planar_obstacle]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: min_clearance, op: ">", value: 0.0, note: "never touches it"}
  - id: compare_planar
    figures: "3.4.1–3.4.2"
    title: "Two planar runs drawn together"
    caption: "(a) straight, (b) around an obstacle"
    claim: "(b) bends away from the straight line of (a)."
    runs:
      - {run: planar_line, label: "(a) straight"}
      - {run: planar_obstacle, label: "(b) around"}
    overlay: true
    checks:
      - run: planar_obstacle
        metric: max_path_deviation
        op: ">"
        value: {run: planar_line, metric: max_path_deviation}
      - {run: planar_line, metric: max_path_deviation, op: "<", value: 0.001}
  - id: spatial
    figures: "4.2.4–4.2.5"
    title: "3-DOF arm goes around a sphere"
    caption: "elbow3; sphere (0.4, 0, 0.25), radius 0.05 m, R = 0.05 m"
    claim: "Avoids the sphere and reaches the target."
    runs: [spatial_sphere, spatial_line]
    overlay: true
    checks:
      - {run: spatial_sphere, metric: reached, op: "==", value: true}
      - {run: spatial_sphere, metric: "max(max_abs_torque)", op: "<=", value: 14}
  - id: moving
    figures: "3.5.3"
    title: "A target on a fast circle"
    caption: "circle of radius 0.04 m, ω = 3 rad/s"
    claim: "Never intercepted."
    runs: [moving_circle]
    checks:
      - {metric: reached, op: "==", value: false}
      - {metric: time_to_reach, op: "<", value: 5, note: "fails on purpose: null"}
  - id: stopped
    figures: "9.9.1"
    title: "A run that stopped on an error"
    claim: "The report still shows its pictures."
    runs: [stopped_run]
    checks:
      - {metric: status, op: "==", value: 3}
  - id: missing
    figures: "9.9.2"
    title: "A run that never ran"
    claim: "The report says so, with no broken picture."
    runs: [never_ran]
    checks:
      - {metric: reached, op: "==", value: true}
)yaml";

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  namespace t = impnav::testing;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const fs::path out = argv[1];
    fs::remove_all(out);
    const fs::path runs = out / "runs";

    t::SynthRun line;
    line.name = "planar_line";
    t::writeSynthRun(runs / line.name, line);
    t::SynthRun around = t::planarAroundCircle("planar_obstacle");
    around.duration = 11.0;
    t::writeSynthRun(runs / around.name, around);
    t::SynthRun sphere = t::spatialAroundSphere("spatial_sphere");
    sphere.torque_limits = {14, 14, 14};
    t::writeSynthRun(runs / sphere.name, sphere);
    t::SynthRun sline = sphere;
    sline.name = "spatial_line";
    sline.obstacle_radius = 0.0;
    sline.bulge = 0.0;
    t::writeSynthRun(runs / sline.name, sline);
    t::SynthRun circle;
    circle.name = "moving_circle";
    circle.circle_radius = 0.04;
    circle.circle_omega = 3.0;
    circle.reached = false;
    circle.duration = 15.0;
    t::writeSynthRun(runs / circle.name, circle);
    t::SynthRun stopped;
    stopped.name = "stopped_run";
    stopped.stop_at = 2.1;
    t::writeSynthRun(runs / stopped.name, stopped);

    const fs::path manifest_file = out / "figures.yaml";
    std::ofstream(manifest_file, std::ios::binary) << kManifest;
    const impnav::Manifest manifest = impnav::loadManifest(manifest_file);
    impnav::ReportOptions options;
    options.command = "impnav_report_fixture";
    const impnav::ReportSummary s = impnav::writeReport(manifest, runs, out / "report", options);
    for (const std::string& w : s.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const std::string& e : s.manifest_errors) std::fprintf(stderr, "error: %s\n", e.c_str());
    std::printf("wrote %s (%d figures pass, %d fail)\n", s.index.c_str(), s.figures_passed,
                s.figures_failed);
    return s.warnings.empty() && s.manifest_errors.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "impnav_report_fixture: %s\n", e.what());
    return 1;
  }
}
