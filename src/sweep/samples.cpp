// The SPEC's `random:` block (src/sweep/spec_parser.hpp) and the samples drawn from it
// (Sweep::Impl::sample): sample i from its own stream (seed, sample, i), keys in the SPEC's order,
// drawn when the sample's runs are built, so the plan holds nothing per sample.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "random.hpp"
#include "spec_parser.hpp"
#include "yaml_text.hpp"

namespace impnav {
namespace sweep_detail {

void SpecParser::readRandom(const yaml::Map& top) {
  const std::optional<yaml::Value> rn = top.get("random");
  if (!rn) return;
  if (!rn->node.IsMap())
    r_.fail(*rn, fmt::format("expected a mapping with samples and key paths, got {}",
                             yaml::describe(rn->node)));
  const YAML::Node samples = rn->node["samples"];
  if (!samples) r_.failAt(*rn, "samples", "missing; how many random samples");
  p_.sample_count = static_cast<std::size_t>(
      r_.integer(r_.child(*rn, "samples", samples, samples.Mark()), 1, kMaxRuns));
  for (auto it = rn->node.begin(); it != rn->node.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == "samples") continue;
    const yaml::Value entry = entryOf(r_, *rn, it->first, it->second);
    p_.sample_keys.push_back(readRandomKey(entry, it->first.Scalar()));
  }
  if (p_.sample_keys.empty())
    r_.fail(*rn, "no key path to sample; add e.g. controller.stiffness: {uniform: [2, 8]}");
  p_.has_random = true;

  // The columns, and each key tried on the base with sample 0's value.
  std::vector<Edit> first;
  p_.sample(0, &first, nullptr);
  for (std::size_t k = 0; k < p_.sample_keys.size(); ++k) {
    random_columns_.push_back(sampleColumns(p_.sample_keys[k]));
    dryRun(r_.child(*rn, p_.sample_keys[k].key, rn->node, rn->mark), p_.sample_keys[k].path,
           materialize(first[k]));
  }
}

SampleKey SpecParser::readRandomKey(const yaml::Value& entry, const std::string& key) const {
  SampleKey k;
  k.path = sweptPath(entry, key);
  k.key = key;
  for (const SampleKey& other : p_.sample_keys)
    if (other.key == k.key) r_.fail(entry, "duplicate key");
  if (!entry.node.IsMap() || entry.node.size() != 1)
    r_.fail(entry, "expected one of {uniform: [lo, hi]}, {log_uniform: [lo, hi]}, "
                   "{choice: [...]}");
  const yaml::Map d(r_, entry, {"uniform", "log_uniform", "choice"});
  if (const auto c = d.get("choice")) {
    k.kind = SampleKey::Kind::choice;
    if (!c->node.IsSequence() || c->node.size() == 0)
      r_.fail(*c, fmt::format("expected a non-empty list of values, got {}",
                              yaml::describe(c->node)));
    std::vector<YAML::Node> values;
    for (std::size_t i = 0; i < c->node.size(); ++i) values.push_back(c->node[i]);
    const Columns columns = columnsFor(key, values);
    for (const YAML::Node& v : values) {
      SweptValue sv{flowYaml(v), {}};
      appendCells(columns, v, sv.cells);
      k.choices.push_back(std::move(sv));
    }
    checkSameArm(*c, k.path, values);
  } else {
    const bool log = d.has("log_uniform");
    readRange(*d.get(log ? "log_uniform" : "uniform"), log, k);
  }
  return k;
}

// {uniform: [lo, hi]} or {log_uniform: [lo, hi]}, numbers or two lists.
void SpecParser::readRange(const yaml::Value& u, bool log, SampleKey& k) const {
  k.kind = log ? SampleKey::Kind::log_uniform : SampleKey::Kind::uniform;
  if (!u.node.IsSequence() || u.node.size() != 2)
    r_.fail(u, fmt::format("expected [lo, hi] (numbers, or two lists for a vector), got {}",
                           yaml::describe(u.node)));
  const std::vector<yaml::Value> ends = r_.items(u);
  if (u.node[0].IsSequence()) {
    k.vector = true;
    k.lo = readNumbers(r_, ends[0]);
    k.hi = readNumbers(r_, ends[1]);
    if (k.lo.size() != k.hi.size()) r_.fail(u, "lo and hi need as many components each");
  } else {
    k.lo = {r_.number(ends[0])};
    k.hi = {r_.number(ends[1])};
  }
  for (std::size_t i = 0; i < k.lo.size(); ++i) {
    if (k.lo[i] > k.hi[i]) r_.fail(u, "lo must be <= hi");
    if (log && !(k.lo[i] > 0.0)) r_.fail(u, "log_uniform needs lo > 0");
  }
}

// A number is one column; a vector one per component; a choice as columnsFor its values says.
Columns SpecParser::sampleColumns(const SampleKey& k) const {
  if (k.kind == SampleKey::Kind::choice) {
    std::vector<YAML::Node> values;
    for (const SweptValue& v : k.choices) values.push_back(YAML::Load(v.yaml));
    return columnsFor(k.key, values);
  }
  Columns c;
  c.components = k.vector;
  if (!k.vector) c.names.push_back(k.key);
  for (std::size_t i = 0; k.vector && i < k.lo.size(); ++i)
    c.names.push_back(fmt::format("{}[{}]", k.key, i));
  return c;
}

}  // namespace sweep_detail

using sweep_detail::Edit;
using sweep_detail::SampleKey;

void Sweep::Impl::sample(std::size_t r, std::vector<Edit>* edits,
                         std::vector<std::string>* cells) const {
  if (!has_random) return;
  sweep_detail::Rng rng(seed, sweep_detail::kStreamSample, static_cast<std::uint64_t>(r));
  for (const SampleKey& k : sample_keys) {
    if (k.kind == SampleKey::Kind::choice) {
      const auto pick = static_cast<std::size_t>(
          rng.integer(0, static_cast<long>(k.choices.size()) - 1));
      if (edits) edits->push_back(Edit{k.path, k.choices[pick].yaml, Edit::Shape::text, {}, 0});
      if (cells) cells->insert(cells->end(), k.choices[pick].cells.begin(),
                               k.choices[pick].cells.end());
      continue;
    }
    std::vector<double> x(k.lo.size());
    for (std::size_t c = 0; c < x.size(); ++c) {
      const double u = rng.uniform();
      x[c] = k.kind == SampleKey::Kind::uniform
                 ? k.lo[c] + (k.hi[c] - k.lo[c]) * u
                 : std::exp(std::log(k.lo[c]) + (std::log(k.hi[c]) - std::log(k.lo[c])) * u);
      x[c] = std::clamp(sweep_detail::toSignificant(x[c]), k.lo[c], k.hi[c]);
    }
    // Numbers: no YAML text to parse per run.
    if (edits)
      edits->push_back(Edit{k.path, "", k.vector ? Edit::Shape::list : Edit::Shape::scalar, x, 0});
    if (cells)
      for (double v : x) cells->push_back(sweep_detail::num(v));
  }
}

}  // namespace impnav
