// Reading a sweep SPEC (src/sweep/spec_parser.hpp): Sweep::load, Sweep::parse, and every block
// but `random:` (samples.cpp) and the scene generator (scenes.cpp).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <regex>
#include <thread>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/io/yaml_reader.hpp"
#include "impnav/sweep/sweep.hpp"
#include "scenes.hpp"
#include "spec_parser.hpp"
#include "yaml_text.hpp"

namespace impnav {
namespace sweep_detail {
namespace {

constexpr std::uintmax_t kMaxSpecBytes = 16u << 20;

}  // namespace

void SpecParser::parse(const YAML::Node& top_node) {
  const yaml::Map top(r_, r_.root(top_node),
                      {"name", "description", "seed", "threads", "base", "grid", "random",
                       "scenes", "variants", "stuck"});
  readHeader(top);
  readBase(top);
  readVariants(top);
  readScenes(top);
  readRandom(top);
  readGrid(top);
  checkRunCount(top);
  for (const Columns& c : grid_columns_)
    p_.columns.insert(p_.columns.end(), c.names.begin(), c.names.end());
  for (const Columns& c : random_columns_)
    p_.columns.insert(p_.columns.end(), c.names.begin(), c.names.end());
}

void SpecParser::readHeader(const yaml::Map& top) {
  p_.name = top.has("name") ? r_.text(*top.get("name"))
                            : std::filesystem::path(p_.origin).stem().string();
  if (const auto n = top.get("description")) p_.description = r_.text(*n);
  if (options_.seed) {
    p_.seed = *options_.seed;
  } else if (const auto n = top.get("seed")) {
    const std::optional<std::uint64_t> seed =
        n->node.IsScalar() && n->node.Tag() == "?" ? parseSweepSeed(n->node.Scalar())
                                                   : std::nullopt;
    if (!seed) r_.fail(*n, fmt::format("{}, got {}", kSeedDomain, yaml::describe(n->node)));
    p_.seed = *seed;
  }
  int threads = options_.threads;
  if (threads <= 0)
    if (const auto n = top.get("threads")) threads = r_.integer(*n, 1, 1024);
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  p_.threads = std::max(threads, 1);
  p_.keep_runs_dir = options_.keep_runs_dir;

  if (const auto n = top.get("stuck")) {
    const yaml::Map stuck(r_, *n, {"window", "distance"});
    if (const auto w = stuck.get("window")) p_.stuck.window = r_.number(*w, yaml::Domain::positive);
    if (const auto d = stuck.get("distance"))
      p_.stuck.distance = r_.number(*d, yaml::Domain::positive);
  }
}

void SpecParser::readBase(const yaml::Map& top) {
  const yaml::Value entry = top.require(
      "base", "a scenario (a mapping, inline) or the path of a scenario file");
  if (entry.node.IsScalar()) {
    std::filesystem::path file = entry.node.Scalar();
    if (file.is_relative()) file = std::filesystem::path(p_.origin).parent_path() / file;
    std::string text;
    try {
      text = readScenarioFile(file);  // what `impnav run` reads: a regular file, size-limited
    } catch (const Error& e) {
      r_.fail(entry, e.what());
    }
    try {
      base_ = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      r_.fail(entry, fmt::format("{}: malformed YAML: {}", file.string(), e.msg));
    }
  } else if (entry.node.IsMap()) {
    base_ = YAML::Clone(entry.node);
  } else {
    r_.fail(entry, fmt::format("expected a scenario (a mapping) or a file path, got {}",
                               yaml::describe(entry.node)));
  }
  if (!base_.IsMap()) r_.fail(entry, "the scenario is not a mapping");
  // An arm's file is relative to the scenario it is written in (the base file, or the SPEC for
  // an inline base); the runs are parsed from text, so it is made absolute here.
  if (YAML::Node robot = base_["robot"]; robot.IsMap() && robot["file"] && robot["file"].IsScalar()) {
    const std::filesystem::path given = robot["file"].Scalar();
    if (!given.empty() && given.is_relative()) {
      const std::filesystem::path from =
          entry.node.IsScalar() ? std::filesystem::path(entry.node.Scalar()) : std::filesystem::path(p_.origin);
      std::filesystem::path dir = from.parent_path();
      if (entry.node.IsScalar() && from.is_relative())
        dir = std::filesystem::path(p_.origin).parent_path() / dir;
      robot["file"] = std::filesystem::absolute(dir / given).lexically_normal().string();
    }
  }
  base_["name"] = "base";
  p_.base_yaml = dumpYaml(base_);
  base_sc_ = checkedScenario(r_, p_.base_yaml, entry,
                             entry.node.IsMap() ? entry.node : YAML::Node());
  p_.dof = armOf(*base_sc_).dof;
  p_.arm = armOf(*base_sc_).name;
  p_.chain = armOf(*base_sc_).chain;
  p_.target_is_map = base_["target"].IsMap();
}

void SpecParser::readVariants(const yaml::Map& top) {
  const std::optional<yaml::Value> vs = top.get("variants");
  if (!vs) {
    p_.variant_names.push_back("base");
    p_.variant_yaml.push_back("{}");
    return;
  }
  if (!vs->node.IsSequence() || vs->node.size() == 0)
    r_.fail(*vs, fmt::format("expected a list of {{name, <overlay keys>...}}, got {}",
                             yaml::describe(vs->node)));
  for (const yaml::Value& v : r_.items(*vs)) readVariant(v);
}

void SpecParser::readVariant(const yaml::Value& v) {
  if (!v.node.IsMap())
    r_.fail(v, fmt::format("expected a mapping with name and overlay keys, got {}",
                           yaml::describe(v.node)));
  const YAML::Node nm = v.node["name"];
  if (!nm || !nm.IsScalar()) r_.failAt(v, "name", "missing; every variant needs a name");
  const yaml::Value name_value = r_.child(v, "name", nm, nm.Mark());
  const std::string name = nm.Scalar();
  static const std::regex safe(R"([A-Za-z0-9_.+-]{1,64})");
  if (!std::regex_match(name, safe) || name == "." || name == "..")
    r_.fail(name_value, fmt::format("\"{}\" must be 1 to 64 letters, digits or _ . + -",
                                    printableExcerpt(name)));
  const auto& names = p_.variant_names;
  if (std::find(names.begin(), names.end(), name) != names.end())
    r_.fail(name_value, fmt::format("another variant is also named '{}'", name));
  YAML::Node overlay(YAML::NodeType::Map);
  for (auto it = v.node.begin(); it != v.node.end(); ++it) {
    const yaml::Value entry = entryOf(r_, v, it->first, it->second);
    const std::string k = it->first.Scalar();
    if (k == "name") continue;
    if (!parsePath(k)) r_.fail(entry, "not a key path (like controller.repulsion.gain)");
    overlay[k] = YAML::Clone(it->second);
  }
  // Dry run on the base.
  YAML::Node trial = YAML::Clone(base_);
  try {
    mergeInto(trial, overlay);
  } catch (const Error& e) {
    r_.fail(v, e.what());
  }
  const AnyScenario vsc =
      checkedScenario(r_, dumpYaml(trial), yaml::Reader::labelled(v, name), YAML::Node());
  if (armOf(vsc) != armOf(*base_sc_))
    r_.fail(v, "a sweep runs one arm; a variant cannot change robot.model");
  p_.variant_names.push_back(name);
  p_.variant_yaml.push_back(dumpYaml(overlay));
}

void SpecParser::readScenes(const yaml::Map& top) {
  const std::optional<yaml::Value> s = top.get("scenes");
  if (!s) return;
  const SceneSpec sp = readSceneSpec(r_, *s, p_.dof);
  p_.margin = sp.margin ? *sp.margin : defaultSceneMargin(base_, p_);
  p_.has_scenes = true;
  generateScenes(r_, *s, sp, *base_sc_, p_);
}

Path SpecParser::sweptPath(const yaml::Value& entry, const std::string& key) const {
  const std::optional<Path> path = parsePath(key);
  if (!path)
    r_.fail(entry, "not a key path (like controller.repulsion.gain, obstacles[0].center or "
                   "start[2])");
  if (path->front().key == "name") r_.fail(entry, "the runs' names are set by the sweep");
  if (path->front().key == "robot" && path->size() >= 2 && (*path)[1].key == "model")
    r_.fail(entry, "a sweep runs one arm; robot.model cannot be swept (one SPEC per arm)");
  if (path->front().key == "robot" && path->size() >= 2 && (*path)[1].key == "file")
    r_.fail(entry, "a sweep runs one arm; robot.file cannot be swept (one SPEC per arm)");
  return *path;
}

void SpecParser::checkSameArm(const yaml::Value& where, const Path& path,
                              const std::vector<YAML::Node>& values) const {
  if (path.size() != 1 || path.front().key != "robot") return;  // robot.model: sweptPath
  const YAML::Node base_model = base_["robot"].IsMap() ? base_["robot"]["model"] : YAML::Node();
  for (const YAML::Node& v : values) {
    const YAML::Node model = v.IsMap() ? v["model"] : YAML::Node();
    if (!model || !model.IsScalar() || !base_model || model.Scalar() != base_model.Scalar())
      r_.fail(where, fmt::format("a sweep runs one arm; every value of robot must keep its "
                                 "model ({}), got {}", p_.arm, flowYaml(v)));
  }
}

void SpecParser::dryRun(const yaml::Value& where, const Path& path,
                        const YAML::Node& value) const {
  YAML::Node trial = YAML::Clone(base_);
  try {
    if (!p_.scene_edits.empty())
      for (const Edit& e : p_.scene_edits[0]) setAt(trial, e.path, materialize(e));
    setAt(trial, path, value);
  } catch (const Error& e) {
    r_.fail(where, e.what());
  }
  trial["name"] = "trial";
  std::optional<AnyScenario> sc;
  try {
    sc = parseScenario(dumpYaml(trial), fmt::format("{}: {}", p_.origin, where.shown));
  } catch (const Error& e) {
    // Only a key the scenario does not know is the SPEC's fault; a value out of its domain makes
    // the runs that use it invalid (status 2), as documented.
    if (e.reason().rfind("unknown key", 0) == 0) r_.fail(where, scenarioProblem(e));
    return;
  }
  if (armOf(*sc) != armOf(*base_sc_))
    r_.fail(where, "a sweep runs one arm; robot.model cannot change");
}

// The grid: the Cartesian product, the first key varying slowest.
void SpecParser::readGrid(const yaml::Map& top) {
  const std::optional<yaml::Value> gn = top.get("grid");
  if (!gn) return;
  if (!gn->node.IsMap() || gn->node.size() == 0)
    r_.fail(*gn, fmt::format("expected a mapping of key paths to lists of values, got {}",
                             yaml::describe(gn->node)));
  std::vector<std::string> seen;
  for (auto it = gn->node.begin(); it != gn->node.end(); ++it) {
    const yaml::Value entry = entryOf(r_, *gn, it->first, it->second);
    const std::string k = it->first.Scalar();
    const yaml::Value at_key{entry.node, entry.path, entry.shown, it->first.Mark()};
    const Path path = sweptPath(at_key, k);
    if (std::find(seen.begin(), seen.end(), k) != seen.end()) r_.fail(at_key, "duplicate key");
    for (const SampleKey& rk : p_.sample_keys)
      if (rk.key == k) r_.fail(at_key, "is also under random:");
    seen.push_back(k);
    if (!entry.node.IsSequence() || entry.node.size() == 0)
      r_.fail(entry, fmt::format("expected a non-empty list of values, got {}",
                                 yaml::describe(entry.node)));
    std::vector<YAML::Node> values;
    for (std::size_t i = 0; i < entry.node.size(); ++i) values.push_back(entry.node[i]);
    checkSameArm(entry, path, values);
    dryRun(entry, path, values[0]);
    const Columns columns = columnsFor(k, values);
    GridKey key{path, {}};
    for (const YAML::Node& v : values) {
      SweptValue sv{flowYaml(v), {}};
      appendCells(columns, v, sv.cells);
      key.values.push_back(std::move(sv));
    }
    p_.grid.push_back(std::move(key));
    grid_columns_.push_back(columns);
  }
  p_.has_grid = true;
}

void SpecParser::checkRunCount(const yaml::Map& top) {
  double points = 1.0;
  for (const GridKey& k : p_.grid) points *= static_cast<double>(k.values.size());
  const double total = points * static_cast<double>(p_.sample_count) *
                       static_cast<double>(std::max<std::size_t>(p_.scenes.size(), 1)) *
                       static_cast<double>(p_.variant_names.size());
  if (total > kMaxRuns)
    r_.fail(top.self(), fmt::format("{:.3g} runs (grid x samples x scenes x variants); at most "
                                    "{:g}", total, kMaxRuns));
  p_.grid_points = static_cast<std::size_t>(points);
}

}  // namespace sweep_detail

std::optional<std::uint64_t> parseSweepSeed(std::string_view text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits) return std::nullopt;
  const std::string s(text);
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return static_cast<std::uint64_t>(v);
}

Sweep Sweep::load(const std::filesystem::path& spec, const SweepOptions& options) {
  return parse(yaml::readInputFile(spec, "sweep SPEC", sweep_detail::kMaxSpecBytes),
               spec.string(), options);
}

Sweep Sweep::parse(const std::string& yaml_text, const std::string& origin,
                   const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto impl = std::make_unique<Impl>();
  impl->origin = origin;
  const yaml::Reader r(origin);
  const YAML::Node top = yaml::loadOneDocument(
      r, yaml_text, "a sweep SPEC",
      "a sweep SPEC is one YAML mapping with base and any of grid, random, scenes, variants");
  if (!top.IsMap())
    r.fail(YAML::Mark::null_mark(), "", "",
           "a sweep SPEC is one YAML mapping with base and any of grid, random, scenes, "
           "variants");
  try {
    sweep_detail::SpecParser(r, *impl, options).parse(top);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: cannot read the YAML: {}", origin, e.what()));
  }
  impl->plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Sweep(std::move(impl));
}

}  // namespace impnav
