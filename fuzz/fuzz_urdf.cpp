// libFuzzer target: the URDF loader (loadUrdfString, src/model/urdf_loader.cpp and the checks of
// src/model/link_tree.cpp) on arbitrary bytes.
//
// Property (a violation aborts, which libFuzzer reports as a crash): the bytes become a Chain, or
// impnav::Error with one printable line that starts with the file name; a Chain it accepts has
// 1 to 8 joints and finite kinematics and dynamics at q = 0 and at every joint's upper limit
// (clamped to +-3), with unit q̇ and τ. Seed corpus: fuzz/corpus/fuzz_urdf/ (the bundled arms and
// a small two-joint arm).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"

namespace {

[[noreturn]] void violated(const std::string& what) {
  std::fprintf(stderr, "fuzz_urdf: property violated: %s\n", what.c_str());
  std::abort();
}

void checkChainAt(const impnav::Chain& c, impnav::ChainData& d, const impnav::ChainVec& q) {
  const impnav::ChainVec ones = impnav::ChainVec::Ones(c.dof);
  impnav::chainForwardDynamics(c, d, q, ones, ones);
  impnav::chainJacobians(c, d);
  impnav::chainJdotQd(c, d, ones);
  if (!d.tool_p.allFinite() || !d.J.allFinite() || !d.M.allFinite() || !d.bias.allFinite() ||
      !d.qdd.allFinite() || !d.Jdot_qd.allFinite())
    violated("an accepted arm has non-finite kinematics or dynamics");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  impnav::Chain chain;
  try {
    chain = impnav::loadUrdfString(text, "fuzz.urdf");
  } catch (const impnav::Error& e) {
    const std::string m = e.what();
    if (m.rfind("fuzz.urdf: ", 0) != 0) violated("the message does not start with the file: " + m);
    for (char c : m)
      if (static_cast<unsigned char>(c) < 32 || c == 127) violated("the message is not one line: " + m);
    return 0;
  }
  if (chain.dof < 1 || chain.dof > impnav::kMaxChainJoints) violated("joint count out of range");
  impnav::ChainData d = impnav::makeChainData(chain);
  checkChainAt(chain, d, impnav::ChainVec::Zero(chain.dof));
  impnav::ChainVec q(chain.dof);
  for (int i = 0; i < chain.dof; ++i) q[i] = std::fmin(3.0, std::fmax(-3.0, chain.joints[i].q_max));
  checkChainAt(chain, d, q);
  return 0;
}
