#include "impnav/sim/integrators.hpp"

#include "impnav/model/arm_terms.hpp"
#include "impnav/model/dynamics.hpp"

namespace impnav {

std::string_view toString(Integrator integrator) {
  switch (integrator) {
    case Integrator::euler: return "euler";
    case Integrator::semi_implicit: return "semi_implicit";
    case Integrator::rk4: return "rk4";
  }
  return "?";
}

std::optional<Integrator> parseIntegrator(std::string_view name) {
  if (name == "euler") return Integrator::euler;
  if (name == "semi_implicit") return Integrator::semi_implicit;
  if (name == "rk4") return Integrator::rk4;
  return std::nullopt;
}

namespace {

// One step with the forward dynamics `fd(model, q, qd, tau)`.
template <int N, class ForwardDynamics>
Vec<N> step(ForwardDynamics fd, const Model<N>& model, PlantState<N>& s, const Vec<N>& tau,
            double dt, Integrator integrator, const Vec<N>* known_qdd = nullptr) {
  const auto accel = [&](const Vec<N>& q, const Vec<N>& qd) { return fd(model, q, qd, tau); };
  const Vec<N> qdd = known_qdd ? *known_qdd : accel(s.q, s.qd);
  switch (integrator) {
    case Integrator::euler: {
      const Vec<N> qd0 = s.qd;
      s.qd = qd0 + qdd * dt;
      s.q = s.q + qd0 * dt + 0.5 * qdd * dt * dt;
      break;
    }
    case Integrator::semi_implicit: {
      s.qd = s.qd + qdd * dt;
      s.q = s.q + s.qd * dt;
      break;
    }
    case Integrator::rk4: {
      const Vec<N> q0 = s.q, v0 = s.qd;
      const Vec<N>& a1 = qdd;
      const Vec<N> v1 = v0;
      const Vec<N> q2 = q0 + 0.5 * dt * v1, v2 = v0 + 0.5 * dt * a1;
      const Vec<N> a2 = accel(q2, v2);
      const Vec<N> q3 = q0 + 0.5 * dt * v2, v3 = v0 + 0.5 * dt * a2;
      const Vec<N> a3 = accel(q3, v3);
      const Vec<N> q4 = q0 + dt * v3, v4 = v0 + dt * a3;
      const Vec<N> a4 = accel(q4, v4);
      s.q = q0 + (dt / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
      s.qd = v0 + (dt / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      break;
    }
  }
  s.t += dt;
  return qdd;
}

}  // namespace

template <int N>
Vec<N> integrate(const Model<N>& model, PlantState<N>& s, const Vec<N>& tau, double dt,
                 Integrator integrator) {
  return step<N>(&forwardDynamicsFast<N>, model, s, tau, dt, integrator);
}

template <int N>
Vec<N> integrateFrom(const Model<N>& model, PlantState<N>& s, const Vec<N>& tau, const Vec<N>& qdd0,
                     double dt, Integrator integrator) {
  return step<N>(&forwardDynamicsFast<N>, model, s, tau, dt, integrator, &qdd0);
}

template <int N>
Vec<N> integrateGeneric(const Model<N>& model, PlantState<N>& s, const Vec<N>& tau, double dt,
                        Integrator integrator) {
  return step<N>(&forwardDynamics<N>, model, s, tau, dt, integrator);
}

template Vec<2> integrate(const Model<2>&, PlantState<2>&, const Vec<2>&, double, Integrator);
template Vec<3> integrate(const Model<3>&, PlantState<3>&, const Vec<3>&, double, Integrator);
template Vec<2> integrateFrom(const Model<2>&, PlantState<2>&, const Vec<2>&, const Vec<2>&, double,
                              Integrator);
template Vec<3> integrateFrom(const Model<3>&, PlantState<3>&, const Vec<3>&, const Vec<3>&, double,
                              Integrator);
template Vec<2> integrateGeneric(const Model<2>&, PlantState<2>&, const Vec<2>&, double,
                                 Integrator);
template Vec<3> integrateGeneric(const Model<3>&, PlantState<3>&, const Vec<3>&, double,
                                 Integrator);

}  // namespace impnav
