// Reading a sweep SPEC (src/sweep/spec_parser.hpp): Sweep::load, Sweep::parse, and every block
// but `random:` (samples.cpp) and the scene generator (scenes.cpp).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <regex>
#include <thread>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/sweep/sweep.hpp"
#include "scenes.hpp"
#include "spec_parser.hpp"
#include "yaml_text.hpp"

namespace impnav {
namespace sweep_detail {
namespace {

constexpr std::uintmax_t kMaxSpecBytes = 16u << 20;

}  // namespace

void SpecParser::parse(const YAML::Node& top) {
  r_.keys(top, "", {"name", "description", "seed", "threads", "base", "grid", "random", "scenes",
                    "variants", "stuck"});
  readHeader(top);
  readBase(top);
  readVariants(top);
  readScenes(top);
  readRandom(top);
  readGrid(top);
  checkRunCount(top);
  expandGrid();
  for (const Columns& c : grid_columns_)
    p_.columns.insert(p_.columns.end(), c.names.begin(), c.names.end());
  for (const Columns& c : random_columns_)
    p_.columns.insert(p_.columns.end(), c.names.begin(), c.names.end());
}

void SpecParser::readHeader(const YAML::Node& top) {
  if (const YAML::Node n = top["name"]) {
    if (!n.IsScalar()) r_.fail(n, "name", "must be a text");
    p_.name = n.Scalar();
  } else {
    p_.name = std::filesystem::path(p_.origin).stem().string();
  }
  if (const YAML::Node n = top["description"]) {
    if (!n.IsScalar()) r_.fail(n, "description", "must be a text");
    p_.description = n.Scalar();
  }
  if (options_.seed) {
    p_.seed = *options_.seed;
  } else if (const YAML::Node n = top["seed"]) {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    const bool digits =
        !s.empty() && s.size() <= 20 && n.Tag() == "?" &&
        std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    errno = 0;
    const unsigned long long v = digits ? std::strtoull(s.c_str(), nullptr, 10) : 0;
    if (!digits || errno == ERANGE)
      r_.fail(n, "seed", fmt::format("must be an integer from 0 to 2^64 - 1, got {}", describe(n)));
    p_.seed = v;
  }
  int threads = options_.threads;
  if (threads <= 0)
    if (const YAML::Node n = top["threads"])
      threads = static_cast<int>(r_.integer(n, "threads", 1, 1024));
  if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
  p_.threads = std::max(threads, 1);
  p_.keep_runs_dir = options_.keep_runs_dir;

  if (const YAML::Node n = top["stuck"]) {
    r_.keys(n, "stuck", {"window", "distance"});
    if (n["window"]) p_.stuck.window = r_.positive(n["window"], "stuck.window");
    if (n["distance"]) p_.stuck.distance = r_.positive(n["distance"], "stuck.distance");
  }
}

void SpecParser::readBase(const YAML::Node& top) {
  const YAML::Node entry = top["base"];
  if (!entry)
    r_.fail(top, "base", "missing; expected a scenario (a mapping, inline) or the path of a "
                         "scenario file");
  if (entry.IsScalar()) {
    std::filesystem::path file = entry.Scalar();
    if (file.is_relative()) file = std::filesystem::path(p_.origin).parent_path() / file;
    std::ifstream in(file, std::ios::binary);
    if (!in) r_.fail(entry, "base", fmt::format("cannot read the scenario file {}", file.string()));
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      base_ = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      r_.fail(entry, "base", fmt::format("{}: malformed YAML: {}", file.string(), e.msg));
    }
  } else if (entry.IsMap()) {
    base_ = YAML::Clone(entry);
  } else {
    r_.fail(entry, "base", fmt::format("expected a scenario (a mapping) or a file path, got {}",
                                       describe(entry)));
  }
  if (!base_.IsMap()) r_.fail(entry, "base", "the scenario is not a mapping");
  base_["name"] = "base";
  p_.base_yaml = dumpYaml(base_);
  base_sc_ = checkedScenario(r_, p_.base_yaml, "base", entry,
                             entry.IsMap() ? entry : YAML::Node());
  p_.dof = armOf(*base_sc_).dof;
  p_.target_is_map = base_["target"].IsMap();
}

void SpecParser::readVariants(const YAML::Node& top) {
  const YAML::Node vs = top["variants"];
  if (!vs) {
    p_.variant_names.push_back("base");
    p_.variant_yaml.push_back("{}");
    return;
  }
  if (!vs.IsSequence() || vs.size() == 0)
    r_.fail(vs, "variants", fmt::format("expected a list of {{name, <overlay keys>...}}, got {}",
                                        describe(vs)));
  for (std::size_t i = 0; i < vs.size(); ++i) readVariant(vs[i], i);
}

void SpecParser::readVariant(const YAML::Node& v, std::size_t i) {
  const std::string path = fmt::format("variants[{}]", i);
  if (!v.IsMap())
    r_.fail(v, path, fmt::format("expected a mapping with name and overlay keys, got {}",
                                 describe(v)));
  const YAML::Node nm = v["name"];
  if (!nm || !nm.IsScalar()) r_.fail(v, path + ".name", "missing; every variant needs a name");
  const std::string name = nm.Scalar();
  static const std::regex safe(R"([A-Za-z0-9_.+-]{1,64})");
  if (!std::regex_match(name, safe) || name == "." || name == "..")
    r_.fail(nm, path + ".name", fmt::format("\"{}\" must be 1 to 64 letters, digits or _ . + -",
                                            printableExcerpt(name)));
  const auto& names = p_.variant_names;
  if (std::find(names.begin(), names.end(), name) != names.end())
    r_.fail(nm, path + ".name", fmt::format("another variant is also named '{}'", name));
  YAML::Node overlay(YAML::NodeType::Map);
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!it->first.IsScalar()) r_.fail(it->first, path, "a key must be a plain name");
    const std::string k = it->first.Scalar();
    if (k == "name") continue;
    if (!parsePath(k))
      r_.fail(it->first, path + "." + k, "not a key path (like controller.repulsion.gain)");
    overlay[k] = YAML::Clone(it->second);
  }
  // Dry run on the base.
  YAML::Node trial = YAML::Clone(base_);
  try {
    mergeInto(trial, overlay);
  } catch (const Error& e) {
    r_.fail(v, path, e.what());
  }
  const AnyScenario vsc =
      checkedScenario(r_, dumpYaml(trial), fmt::format("{} ({})", path, name), v, YAML::Node());
  if (armOf(vsc) != armOf(*base_sc_))
    r_.fail(v, path, "a sweep runs one arm; a variant cannot change robot.model");
  p_.variant_names.push_back(name);
  p_.variant_yaml.push_back(dumpYaml(overlay));
}

void SpecParser::readScenes(const YAML::Node& top) {
  const YAML::Node s = top["scenes"];
  if (!s) return;
  const SceneSpec sp = readSceneSpec(r_, s, p_.dof);
  p_.margin = sp.margin ? *sp.margin : defaultSceneMargin(base_, p_);
  p_.has_scenes = true;
  generateScenes(r_, s, sp, *base_sc_, p_);
}

Path SpecParser::sweptPath(const YAML::Node& key, const std::string& parent) const {
  if (!key.IsScalar()) r_.fail(key, parent, "a key must be a key path");
  const std::string k = key.Scalar();
  const std::optional<Path> path = parsePath(k);
  if (!path)
    r_.fail(key, parent + "." + k, "not a key path (like controller.repulsion.gain, "
                                   "obstacles[0].center or start[2])");
  if (path->front().key == "name")
    r_.fail(key, parent + "." + k, "the runs' names are set by the sweep");
  return *path;
}

void SpecParser::dryRun(const YAML::Node& where, const std::string& spec_path, const Path& path,
                        const YAML::Node& value) const {
  YAML::Node trial = YAML::Clone(base_);
  try {
    if (!p_.scene_edits.empty())
      for (const Edit& e : p_.scene_edits[0]) setAt(trial, e.path, materialize(e));
    setAt(trial, path, value);
  } catch (const Error& e) {
    r_.fail(where, spec_path, e.what());
  }
  trial["name"] = "trial";
  const std::string trial_origin = fmt::format("{}: {}", p_.origin, spec_path);
  try {
    const AnyScenario sc = parseScenario(dumpYaml(trial), trial_origin);
    if (armOf(sc) != armOf(*base_sc_))
      r_.fail(where, spec_path, "a sweep runs one arm; robot.model cannot change");
  } catch (const Error& e) {
    const std::string m = stripScenarioMessage(e.what(), trial_origin);
    if (m.find(": unknown key") != std::string::npos) r_.fail(where, spec_path, m);
  }
}

// The grid: the Cartesian product, the first key varying slowest.
void SpecParser::readGrid(const YAML::Node& top) {
  const YAML::Node gn = top["grid"];
  if (!gn) return;
  if (!gn.IsMap() || gn.size() == 0)
    r_.fail(gn, "grid", fmt::format("expected a mapping of key paths to lists of values, got {}",
                                    describe(gn)));
  std::vector<std::string> seen;
  for (auto it = gn.begin(); it != gn.end(); ++it) {
    const Path path = sweptPath(it->first, "grid");
    const std::string k = it->first.Scalar();
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
      r_.fail(it->first, "grid." + k, "duplicate key");
    for (const RandomKey& rk : random_)
      if (rk.key == k) r_.fail(it->first, "grid." + k, "is also under random:");
    seen.push_back(k);
    const YAML::Node list = it->second;
    if (!list.IsSequence() || list.size() == 0)
      r_.fail(list, "grid." + k, fmt::format("expected a non-empty list of values, got {}",
                                             describe(list)));
    std::vector<YAML::Node> values;
    for (std::size_t i = 0; i < list.size(); ++i) values.push_back(list[i]);
    dryRun(list, "grid." + k, path, values[0]);
    grid_paths_.push_back(path);
    grid_columns_.push_back(columnsFor(k, values));
    grid_values_.push_back(std::move(values));
  }
  p_.has_grid = true;
}

void SpecParser::checkRunCount(const YAML::Node& top) const {
  double points = 1.0;
  for (const auto& v : grid_values_) points *= static_cast<double>(v.size());
  const double total = points * static_cast<double>(samples_) *
                       static_cast<double>(std::max<std::size_t>(p_.scenes.size(), 1)) *
                       static_cast<double>(p_.variant_names.size());
  if (total > kMaxRuns)
    r_.fail(top, "", fmt::format("{:.3g} runs (grid x samples x scenes x variants); at most {:g}",
                                 total, kMaxRuns));
}

void SpecParser::expandGrid() {
  std::size_t points = 1;
  for (const auto& v : grid_values_) points *= v.size();
  for (std::size_t g = 0; g < points; ++g) {
    std::vector<Edit> edits;
    std::vector<std::string> cells;
    std::size_t rest = g;
    std::vector<std::size_t> pick(grid_values_.size());
    for (std::size_t k = grid_values_.size(); k-- > 0;) {
      pick[k] = rest % grid_values_[k].size();
      rest /= grid_values_[k].size();
    }
    for (std::size_t k = 0; k < grid_values_.size(); ++k) {
      const YAML::Node& v = grid_values_[k][pick[k]];
      edits.push_back(Edit{grid_paths_[k], flowYaml(v), Edit::Shape::text, {}, 0});
      appendCells(grid_columns_[k], v, cells);
    }
    p_.grid_edits.push_back(std::move(edits));
    p_.grid_cells.push_back(std::move(cells));
  }
}

}  // namespace sweep_detail

Sweep Sweep::load(const std::filesystem::path& spec, const SweepOptions& options) {
  const std::string origin = spec.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec, ec))
    throw Error(fmt::format("{}: cannot read the sweep SPEC: {}", origin,
                            std::filesystem::exists(spec, ec) ? "not a regular file"
                                                              : "no such file"));
  if (std::filesystem::file_size(spec, ec) > sweep_detail::kMaxSpecBytes)
    throw Error(fmt::format("{}: the SPEC is larger than {} bytes", origin,
                            sweep_detail::kMaxSpecBytes));
  std::ifstream in(spec, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the sweep SPEC", origin));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse(text, origin, options);
}

Sweep Sweep::parse(const std::string& yaml_text, const std::string& origin,
                   const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto impl = std::make_unique<Impl>();
  impl->origin = origin;
  const sweep_detail::SpecReader r(origin);
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark, "", fmt::format("malformed YAML: {}", e.msg));
  }
  if (docs.size() != 1 || !docs[0].IsMap())
    r.fail(YAML::Mark::null_mark(), "",
           "a sweep SPEC is one YAML mapping with base and any of grid, random, scenes, "
           "variants");
  try {
    sweep_detail::SpecParser(r, *impl, options).parse(docs[0]);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: cannot read the YAML: {}", origin, e.what()));
  }
  impl->plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Sweep(std::move(impl));
}

}  // namespace impnav
