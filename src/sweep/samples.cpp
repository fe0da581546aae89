// The SPEC's `random:` block (src/sweep/spec_parser.hpp): the distributions, and the samples
// drawn from them, sample i from its own stream (seed, sample, i), keys in the SPEC's order.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "impnav/io/parse.hpp"
#include "random.hpp"
#include "spec_parser.hpp"
#include "yaml_text.hpp"

namespace impnav::sweep_detail {
namespace {

std::string listYaml(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

}  // namespace

void SpecParser::readRandom(const YAML::Node& top) {
  if (const YAML::Node rn = top["random"]) {
    if (!rn.IsMap())
      r_.fail(rn, "random", fmt::format("expected a mapping with samples and key paths, got {}",
                                        describe(rn)));
    if (!rn["samples"]) r_.fail(rn, "random.samples", "missing; how many random samples");
    samples_ = r_.integer(rn["samples"], "random.samples", 1, static_cast<long>(kMaxRuns));
    for (auto it = rn.begin(); it != rn.end(); ++it) {
      if (it->first.IsScalar() && it->first.Scalar() == "samples") continue;
      random_.push_back(readRandomKey(it->first, it->second));
    }
    if (random_.empty())
      r_.fail(rn, "random", "no key path to sample; add e.g. "
                            "controller.stiffness: {uniform: [2, 8]}");
    p_.has_random = true;
  }
  expandSamples(top);
}

RandomKey SpecParser::readRandomKey(const YAML::Node& key, const YAML::Node& d) const {
  RandomKey k;
  k.path = sweptPath(key, "random");
  k.key = key.Scalar();
  const std::string kp = "random." + k.key;
  for (const RandomKey& other : random_)
    if (other.key == k.key) r_.fail(key, kp, "duplicate key");
  if (!d.IsMap() || d.size() != 1)
    r_.fail(d, kp, "expected one of {uniform: [lo, hi]}, {log_uniform: [lo, hi]}, "
                   "{choice: [...]}");
  r_.keys(d, kp, {"uniform", "log_uniform", "choice"});
  if (const YAML::Node c = d["choice"]) {
    k.kind = RandomKey::Kind::choice;
    if (!c.IsSequence() || c.size() == 0)
      r_.fail(c, kp + ".choice", fmt::format("expected a non-empty list of values, got {}",
                                             describe(c)));
    k.choices = c;
  } else {
    readRange(d, kp, k);
  }
  return k;
}

// {uniform: [lo, hi]} or {log_uniform: [lo, hi]}, numbers or two lists.
void SpecParser::readRange(const YAML::Node& d, const std::string& kp, RandomKey& k) const {
  const bool log = bool(d["log_uniform"]);
  k.kind = log ? RandomKey::Kind::log_uniform : RandomKey::Kind::uniform;
  const YAML::Node u = log ? d["log_uniform"] : d["uniform"];
  const std::string up = kp + (log ? ".log_uniform" : ".uniform");
  if (!u.IsSequence() || u.size() != 2)
    r_.fail(u, up, fmt::format("expected [lo, hi] (numbers, or two lists for a vector), got {}",
                               describe(u)));
  if (u[0].IsSequence()) {
    k.vector = true;
    k.lo = r_.numbers(u[0], up + "[0]");
    k.hi = r_.numbers(u[1], up + "[1]");
    if (k.lo.size() != k.hi.size()) r_.fail(u, up, "lo and hi need as many components each");
  } else {
    k.lo = {r_.number(u[0], up + "[0]")};
    k.hi = {r_.number(u[1], up + "[1]")};
  }
  for (std::size_t i = 0; i < k.lo.size(); ++i) {
    if (k.lo[i] > k.hi[i]) r_.fail(u, up, "lo must be <= hi");
    if (log && !(k.lo[i] > 0.0)) r_.fail(u, up, "log_uniform needs lo > 0");
  }
}

// Every sample's value of every key: sample i from stream (seed, sample, i), keys in order.
std::vector<std::vector<YAML::Node>> SpecParser::drawSamples() const {
  std::vector<std::vector<YAML::Node>> drawn(static_cast<std::size_t>(samples_));
  for (long i = 0; i < samples_ && p_.has_random; ++i) {
    Rng rng(p_.seed, kStreamSample, static_cast<std::uint64_t>(i));
    for (const RandomKey& k : random_) {
      YAML::Node v;
      if (k.kind == RandomKey::Kind::choice) {
        v = YAML::Clone(k.choices[static_cast<std::size_t>(
            rng.integer(0, static_cast<long>(k.choices.size()) - 1))]);
      } else {
        std::vector<double> x(k.lo.size());
        for (std::size_t c = 0; c < x.size(); ++c) {
          const double u = rng.uniform();
          x[c] = k.kind == RandomKey::Kind::uniform
                     ? k.lo[c] + (k.hi[c] - k.lo[c]) * u
                     : std::exp(std::log(k.lo[c]) + (std::log(k.hi[c]) - std::log(k.lo[c])) * u);
          x[c] = std::clamp(toSignificant(x[c]), k.lo[c], k.hi[c]);
        }
        v = YAML::Load(k.vector ? listYaml(x) : num(x[0]));
      }
      drawn[static_cast<std::size_t>(i)].push_back(v);
    }
  }
  return drawn;
}

// The samples' edits and runs.csv cells; each key tried on the base with sample 0's value.
void SpecParser::expandSamples(const YAML::Node& top) {
  const std::vector<std::vector<YAML::Node>> drawn = drawSamples();
  for (std::size_t k = 0; k < random_.size(); ++k) {
    std::vector<YAML::Node> values;
    if (random_[k].kind == RandomKey::Kind::choice)
      for (std::size_t i = 0; i < random_[k].choices.size(); ++i)
        values.push_back(random_[k].choices[i]);
    else
      for (const auto& d : drawn) values.push_back(d[k]);
    random_columns_.push_back(columnsFor(random_[k].key, values));
    if (!drawn.empty())
      dryRun(top["random"], "random." + random_[k].key, random_[k].path, drawn[0][k]);
  }
  for (long i = 0; i < samples_; ++i) {
    std::vector<Edit> edits;
    std::vector<std::string> cells;
    for (std::size_t k = 0; k < random_.size(); ++k) {
      const YAML::Node& v = drawn[static_cast<std::size_t>(i)][k];
      Edit e{random_[k].path, flowYaml(v), Edit::Shape::text, {}, 0};
      if (random_[k].kind != RandomKey::Kind::choice) {  // numbers: no YAML parse per run
        e.shape = random_[k].vector ? Edit::Shape::list : Edit::Shape::scalar;
        if (random_[k].vector)
          for (std::size_t c = 0; c < v.size(); ++c)
            e.numbers.push_back(*parseFiniteDouble(v[c].Scalar()));
        else
          e.numbers.push_back(*parseFiniteDouble(v.Scalar()));
      }
      edits.push_back(std::move(e));
      appendCells(random_columns_[k], v, cells);
    }
    p_.sample_edits.push_back(std::move(edits));
    p_.sample_cells.push_back(std::move(cells));
  }
}

}  // namespace impnav::sweep_detail
