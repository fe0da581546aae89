#include "impnav/model/model.hpp"

#include <cmath>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/model/arm_terms.hpp"

namespace impnav {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

// `key`: the ArmParameters field at fault, as a scenario's robot block spells it
// ("links[1].length"), carried as data (Error::key()) for loaders to place the message.
void require(bool ok, const std::string& what, std::string key) {
  if (!ok) throw Error(what, ErrorSite{"", std::move(key), what, 0});
}

Mat3 rotX(double a) {
  Mat3 R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}

// Craig's DH table of A.1.1: frame 1 at (0, 0, L1) turning about z0; frame 2 turned +90 deg
// about x1 (so z2 = -y1 and a positive q2 raises the arm); frame 3 at L2 along x2.
void elbow3Chain(const ArmParameters<3>& p, Model<3>& m) {
  m.joint_origin[0] = Vec3(0.0, 0.0, p.base_height);
  m.joint_rotation[1] = rotX(kPi / 2.0);
  m.joint_rotation[1](1, 1) = 0.0;  // exact zeros instead of cos(pi/2) ~ 6e-17
  m.joint_rotation[1](2, 2) = 0.0;
  m.joint_origin[2] = Vec3(p.links[1].length, 0.0, 0.0);
  m.tool = Vec3(p.links[2].length, 0.0, 0.0);
}

// Two joints about parallel z axes in the base plane.
void planar2Chain(const ArmParameters<2>& p, Model<2>& m) {
  m.joint_origin[1] = Vec3(p.links[0].length, 0.0, 0.0);
  m.tool = Vec3(p.links[1].length, 0.0, 0.0);
}

}  // namespace

template <int N>
void checkParameters(const ArmParameters<N>& p) {
  for (int i = 0; i < N; ++i) {
    const auto& l = p.links[i];
    const std::string link = fmt::format("link {}", i + 1);
    const bool needs_length = !(p.kind == ArmKind::elbow3 && i == 0);
    if (needs_length)
      require(std::isfinite(l.length) && l.length > 0.0,
              fmt::format("{} length must be a finite number > 0 m, got {}", link, l.length),
              fmt::format("links[{}].length", i));
    require(std::isfinite(l.mass) && l.mass > 0.0,
            fmt::format("{} mass must be a finite number > 0 kg, got {}", link, l.mass),
            fmt::format("links[{}].mass", i));
    require(std::isfinite(l.com), fmt::format("{} centre of mass must be finite, got {}", link, l.com),
            fmt::format("links[{}].com", i));
    require(finite(l.inertia) && (l.inertia.array() >= 0.0).all(),
            fmt::format("{} inertia must be finite and >= 0 kg m^2, got [{}, {}, {}]", link,
                        l.inertia.x(), l.inertia.y(), l.inertia.z()),
            fmt::format("links[{}].inertia", i));
    require(std::isfinite(p.q_min[i]) && std::isfinite(p.q_max[i]) && p.q_min[i] < p.q_max[i],
            fmt::format("joint {} limits must be finite with min < max, got [{}, {}]", i + 1,
                        p.q_min[i], p.q_max[i]),
            fmt::format("joint_limits[{}]", i));
    require(!std::isnan(p.tau_max[i]) && p.tau_max[i] > 0.0,
            fmt::format("joint {} torque limit must be > 0 N m, got {}", i + 1, p.tau_max[i]),
            fmt::format("torque_limits[{}]", i));
    require(std::isfinite(p.viscous[i]) && p.viscous[i] >= 0.0,
            fmt::format("joint {} viscous friction must be finite and >= 0, got {}", i + 1, p.viscous[i]),
            "friction.viscous");
    require(std::isfinite(p.coulomb[i]) && p.coulomb[i] >= 0.0,
            fmt::format("joint {} Coulomb friction must be finite and >= 0, got {}", i + 1, p.coulomb[i]),
            "friction.coulomb");
  }
  require(std::isfinite(p.base_height) && p.base_height >= 0.0,
          fmt::format("base height L1 must be finite and >= 0 m, got {}", p.base_height),
          "base_height");
  require(finite(p.gravity), "gravity must be finite", "gravity");
  require(std::isfinite(p.payload) && p.payload >= 0.0,
          fmt::format("payload must be finite and >= 0 kg, got {}", p.payload), "payload");
}

template <int N>
Model<N> buildModel(const ArmParameters<N>& p) {
  checkParameters(p);
  Model<N> m;
  m.params = p;
  m.gravity = p.gravity;
  for (int i = 0; i < N; ++i) {
    m.joint_rotation[i] = Mat3::Identity();
    m.joint_origin[i] = Vec3::Zero();
    m.body_mass[i] = p.links[i].mass;
    m.body_com[i] = Vec3(p.links[i].com, 0.0, 0.0);
    m.body_inertia[i] = p.links[i].inertia.asDiagonal();
  }
  // The chain of the arm the parameters describe (its kind is data; a kernel for each kind).
  switch (p.kind) {
    case ArmKind::elbow3:
      if constexpr (N == 3) {
        elbow3Chain(p, m);
        break;
      }
      throw Error(fmt::format("elbow3 has 3 joints; these parameters have {}", N));
    case ArmKind::planar2:
      if constexpr (N == 2) {
        planar2Chain(p, m);
        break;
      }
      throw Error(fmt::format("planar2 has 2 joints; these parameters have {}", N));
  }
  // Fold the payload (a point mass at the tool point) into the last body.
  if (p.payload > 0.0) {
    const int k = N - 1;
    const double m0 = m.body_mass[k];
    const double mt = m0 + p.payload;
    const Vec3 c0 = m.body_com[k];
    const Vec3 c = (m0 * c0 + p.payload * m.tool) / mt;
    auto shift = [](double mass, const Vec3& d) {
      return Mat3(mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
    };
    m.body_inertia[k] = m.body_inertia[k] + shift(m0, c0 - c) + shift(p.payload, m.tool - c);
    m.body_mass[k] = mt;
    m.body_com[k] = c;
  }
  m.structure = structureOf(m);
  m.closed_form = m.structure != ArmStructure::general;
  for (const LinkParameters& link : p.links) m.reach += link.length;
  return m;
}

template Model<2> buildModel(const ArmParameters<2>&);
template Model<3> buildModel(const ArmParameters<3>&);
template void checkParameters(const ArmParameters<2>&);
template void checkParameters(const ArmParameters<3>&);

}  // namespace impnav
