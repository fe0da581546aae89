// The plan of a sweep and what it tells about each run (src/sweep/plan.hpp).
#include "plan.hpp"

#include <fmt/format.h>

#include "yaml_text.hpp"

namespace impnav {
namespace sweep_detail {

ArmOf armOf(const AnyScenario& s) {
  return visitScenario(
      s, Overloaded{[](const ChainScenario& c) { return ArmOf{c.robot, 3, c.dof(), true}; },
                    [](const auto& x, auto dof) { return ArmOf{x.arm.name, dof(), dof(), false}; }});
}

Columns columnsFor(const std::string& key, const std::vector<YAML::Node>& values) {
  std::size_t width = 0;
  bool all_scalar = true, all_lists = true;
  for (const YAML::Node& v : values) {
    all_scalar = all_scalar && v.IsScalar();
    bool scalars = v.IsSequence() && v.size() > 0;
    if (scalars)
      for (std::size_t i = 0; i < v.size(); ++i) scalars = scalars && v[i].IsScalar();
    if (scalars && (width == 0 || width == v.size()))
      width = v.size();
    else
      all_lists = false;
  }
  Columns c;
  if (!all_scalar && all_lists && width > 0) {
    c.components = true;
    for (std::size_t i = 0; i < width; ++i) c.names.push_back(fmt::format("{}[{}]", key, i));
  } else {
    c.names.push_back(key);
  }
  return c;
}

void appendCells(const Columns& c, const YAML::Node& v, std::vector<std::string>& cells) {
  if (c.components) {
    for (std::size_t i = 0; i < v.size(); ++i) cells.push_back(v[i].Scalar());
  } else {
    cells.push_back(v.IsScalar() ? v.Scalar() : flowYaml(v));
  }
}

}  // namespace sweep_detail

using sweep_detail::dumpYaml;
using sweep_detail::Edit;

std::string Sweep::Impl::runName(std::size_t run) const {
  return fmt::format("run{:06}-{}", run, variant_names[split(run).v]);
}

std::string Sweep::Impl::runOrigin(std::size_t run) const {
  return fmt::format("{}: run {} ({})", origin, run, runName(run));
}

YAML::Node Sweep::Impl::build(const YAML::Node& base, const std::vector<YAML::Node>& overlays,
                              std::size_t run) const {
  const Index ix = split(run);
  YAML::Node n = YAML::Clone(base);
  auto apply = [&](const std::vector<Edit>& edits) {
    for (const Edit& e : edits) sweep_detail::setAt(n, e.path, sweep_detail::materialize(e));
  };
  std::vector<Edit> edits;
  if (!scene_edits.empty()) apply(scene_edits[ix.s]);
  sample(ix.r, &edits, nullptr);
  apply(edits);
  edits.clear();
  gridPoint(ix.g, &edits, nullptr);
  apply(edits);
  if (overlays[ix.v].IsMap()) sweep_detail::mergeInto(n, overlays[ix.v]);
  n["name"] = runName(run);
  return n;
}

std::vector<YAML::Node> Sweep::Impl::loadOverlays() const {
  std::vector<YAML::Node> out;
  for (const std::string& y : variant_yaml) out.push_back(YAML::Load(y));
  return out;
}

std::vector<std::string> Sweep::Impl::parameterValues(std::size_t run) const {
  const Index ix = split(run);
  std::vector<std::string> out;
  gridPoint(ix.g, nullptr, &out);
  sample(ix.r, nullptr, &out);
  return out;
}

void Sweep::Impl::gridPoint(std::size_t g, std::vector<Edit>* edits,
                            std::vector<std::string>* cells) const {
  std::vector<std::size_t> pick(grid.size());
  for (std::size_t k = grid.size(); k-- > 0;) {  // the first key varies slowest
    pick[k] = g % grid[k].values.size();
    g /= grid[k].values.size();
  }
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const sweep_detail::SweptValue& v = grid[k].values[pick[k]];
    if (edits) edits->push_back(Edit{grid[k].path, v.yaml, Edit::Shape::text, {}, 0});
    if (cells) cells->insert(cells->end(), v.cells.begin(), v.cells.end());
  }
}

// ---------------------------------------------------------------------------------------------
// Sweep: construction and accessors

Sweep::Sweep(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Sweep::Sweep(Sweep&&) noexcept = default;
Sweep& Sweep::operator=(Sweep&&) noexcept = default;
Sweep::~Sweep() = default;

const std::string& Sweep::name() const { return impl_->name; }
std::uint64_t Sweep::seed() const { return impl_->seed; }
int Sweep::threads() const { return impl_->threads; }
std::size_t Sweep::runCount() const { return impl_->runs(); }
std::size_t Sweep::gridPoints() const { return impl_->G(); }
std::size_t Sweep::samples() const { return impl_->R(); }
const std::vector<SweepScene>& Sweep::scenes() const { return impl_->scenes; }
double Sweep::sceneMargin() const { return impl_->margin; }
double Sweep::planSeconds() const { return impl_->plan_s; }
const std::vector<std::string>& Sweep::variants() const { return impl_->variant_names; }
const StuckCriterion& Sweep::stuck() const { return impl_->stuck; }
const std::vector<std::string>& Sweep::parameterColumns() const { return impl_->columns; }
std::vector<std::string> Sweep::parameterValues(std::size_t run) const {
  return impl_->parameterValues(run);
}
std::size_t Sweep::variantOf(std::size_t run) const { return impl_->split(run).v; }

std::string Sweep::scenarioYaml(std::size_t run) const {
  const YAML::Node base = YAML::Load(impl_->base_yaml);
  return dumpYaml(impl_->build(base, impl_->loadOverlays(), run));
}

}  // namespace impnav
