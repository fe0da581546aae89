// buildModel / checkParameters (src/model/model.cpp): a bad parameter is named in words and its
// field carried as data (Error::key()), for loaders to place the message in their file.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/model/model.hpp"

namespace impnav {
namespace {

template <int N>
std::string keyOf(const ArmParameters<N>& p) {
  try {
    checkParameters(p);
  } catch (const Error& e) {
    return e.key();
  }
  return "(accepted)";
}

TEST(CheckParameters, EachBadFieldCarriesItsKey) {
  {
    auto p = elbow3Parameters();
    p.links[2].length = -1.0;
    EXPECT_EQ(keyOf(p), "links[2].length");
  }
  {
    auto p = planar2Parameters();
    p.links[0].mass = 0.0;
    EXPECT_EQ(keyOf(p), "links[0].mass");
  }
  {
    auto p = elbow3Parameters();
    p.links[1].inertia.x() = -1.0;
    EXPECT_EQ(keyOf(p), "links[1].inertia");
  }
  {
    auto p = elbow3Parameters();
    p.q_min[1] = p.q_max[1];
    EXPECT_EQ(keyOf(p), "joint_limits[1]");
  }
  {
    auto p = planar2Parameters();
    p.tau_max[1] = 0.0;
    EXPECT_EQ(keyOf(p), "torque_limits[1]");
  }
  {
    auto p = planar2Parameters();
    p.coulomb[0] = -1.0;
    EXPECT_EQ(keyOf(p), "friction.coulomb");
  }
  {
    auto p = elbow3Parameters();
    p.payload = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(keyOf(p), "payload");
  }
  EXPECT_EQ(keyOf(elbow3Parameters()), "(accepted)");
}

TEST(CheckParameters, TheMessageStaysInWords) {
  auto p = elbow3Parameters();
  p.links[1].length = 0.0;
  try {
    buildModel(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("link 2 length must be", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace impnav
