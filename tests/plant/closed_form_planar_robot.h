#pragma once

// An independent, closed-form Lagrangian model of the planar free-floating robot, written
// from the geometry alone (no Simbody), used as the reference in the plant tests.
//
// Every material point of interest is r(q) = (x, y) + sum_t L_t e(phi_t(q)) with
// e(phi) = (cos phi, sin phi) and phi_t = s_t . q + alpha_t (s_t a 0/1 selector of theta and
// of the joint angles up to the term's link). Then, exactly:
//   J = dr/dq = [0 | I2 | 0] + sum_t L_t e_perp(phi_t) s_t^T,  e_perp = (-sin, cos),
//   dJ/dq_k = -sum_t L_t e(phi_t) s_t[k] s_t^T,   Jdot v = -sum_t L_t e(phi_t) (s_t . v)^2,
//   H = sum_b m_b J_b^T J_b + I_b s_b s_b^T       (T = 1/2 v^T H v),
//   V_i = sum_jk (dH_ij/dq_k - 1/2 dH_jk/dq_i) v_j v_k   (Lagrange's equations, Christoffel).

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Dense>

#include "plant/model/robot_parameters.h"

namespace iac::testing {

class ClosedFormPlanarRobot {
 public:
  struct Term {
    double length;
    double alpha;
    Eigen::VectorXd s;  // dphi/dq
  };
  struct Point {
    std::vector<Term> terms;
  };
  struct Body {
    double mass, inertia;
    Point com;
    Eigen::VectorXd s_angle;  // d(body angle)/dq
  };

  /// `with_payload`: the point-mass payload (payload_mass, payload_inertia) rigid at the tip.
  ClosedFormPlanarRobot(const RobotParameters& p, bool with_payload) {
    n_ = p.num_joints();
    const int m = 3 + n_;
    Eigen::VectorXd s = Eigen::VectorXd::Zero(m);
    s[0] = 1.0;  // theta
    bodies_.push_back({p.base_mass, p.base_inertia, Point{}, s});
    Point joint;  // joint 1: the mount, rotating with the base
    joint.terms.push_back({p.mount.norm(), std::atan2(p.mount.y(), p.mount.x()), s});
    for (int i = 0; i < n_; ++i) {
      s[3 + i] = 1.0;
      Point com = joint;
      com.terms.push_back({p.links[i].com_offset, 0.0, s});
      bodies_.push_back({p.links[i].mass, p.links[i].inertia, com, s});
      joint.terms.push_back({p.links[i].length, 0.0, s});
    }
    tip_ = joint;
    if (with_payload && p.payload_mass > 0) {
      bodies_.push_back({p.payload_mass, p.payload_inertia, tip_, s});
    }
  }

  Eigen::Vector2d Position(const Point& point, const Eigen::VectorXd& q) const {
    Eigen::Vector2d r(q[1], q[2]);
    for (const Term& t : point.terms) r += t.length * E(Phi(t, q));
    return r;
  }
  Eigen::MatrixXd Jacobian(const Point& point, const Eigen::VectorXd& q) const {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2, 3 + n_);
    J(0, 1) = 1.0;
    J(1, 2) = 1.0;
    for (const Term& t : point.terms) J += t.length * EPerp(Phi(t, q)) * t.s.transpose();
    return J;
  }
  Eigen::MatrixXd JacobianDerivative(const Point& point, const Eigen::VectorXd& q, int k) const {
    Eigen::MatrixXd dJ = Eigen::MatrixXd::Zero(2, 3 + n_);
    for (const Term& t : point.terms) dJ -= t.length * t.s[k] * E(Phi(t, q)) * t.s.transpose();
    return dJ;
  }
  Eigen::Vector2d Bias(const Point& point, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v) const {
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    for (const Term& t : point.terms) b -= t.length * std::pow(t.s.dot(v), 2) * E(Phi(t, q));
    return b;
  }

  Eigen::MatrixXd H(const Eigen::VectorXd& q) const {
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3 + n_, 3 + n_);
    for (const Body& b : bodies_) {
      const Eigen::MatrixXd J = Jacobian(b.com, q);
      h += b.mass * J.transpose() * J + b.inertia * b.s_angle * b.s_angle.transpose();
    }
    return h;
  }
  Eigen::MatrixXd dH(const Eigen::VectorXd& q, int k) const {
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3 + n_, 3 + n_);
    for (const Body& b : bodies_) {
      const Eigen::MatrixXd J = Jacobian(b.com, q);
      const Eigen::MatrixXd dJ = JacobianDerivative(b.com, q, k);
      h += b.mass * (dJ.transpose() * J + J.transpose() * dJ);
    }
    return h;
  }
  Eigen::VectorXd V(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    const int m = 3 + n_;
    Eigen::MatrixXd Hdot = Eigen::MatrixXd::Zero(m, m);
    Eigen::VectorXd half_grad(m);
    for (int k = 0; k < m; ++k) {
      const Eigen::MatrixXd dHk = dH(q, k);
      Hdot += dHk * v[k];
      half_grad[k] = 0.5 * v.dot(dHk * v);
    }
    return Hdot * v - half_grad;
  }

  /// Reduced model of eq. (46).
  void Reduced(const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::MatrixXd* H_m,
               Eigen::VectorXd* V_m) const {
    const Eigen::MatrixXd h = H(q);
    const Eigen::VectorXd c = V(q, v);
    const Eigen::Matrix3d hss = h.topLeftCorner(3, 3);
    const Eigen::MatrixXd hsm = h.topRightCorner(3, n_);
    *H_m = h.bottomRightCorner(n_, n_) - hsm.transpose() * hss.inverse() * hsm;
    *V_m = c.tail(n_) - hsm.transpose() * hss.inverse() * c.head(3);
  }

  Eigen::Vector2d TipPosition(const Eigen::VectorXd& q) const { return Position(tip_, q); }
  Eigen::MatrixXd TipJacobian(const Eigen::VectorXd& q) const { return Jacobian(tip_, q); }
  Eigen::Vector2d TipBias(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    return Bias(tip_, q, v);
  }

  double KineticEnergy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    return 0.5 * v.dot(H(q) * v);
  }
  /// (p_x, p_y, L_z about the inertial origin).
  Eigen::Vector3d Momentum(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    for (const Body& b : bodies_) {
      const Eigen::Vector2d r = Position(b.com, q);
      const Eigen::Vector2d rd = Jacobian(b.com, q) * v;
      h.head<2>() += b.mass * rd;
      h[2] += b.mass * (r.x() * rd.y() - r.y() * rd.x()) + b.inertia * b.s_angle.dot(v);
    }
    return h;
  }

  int n() const { return n_; }

 private:
  static double Phi(const Term& t, const Eigen::VectorXd& q) { return t.s.dot(q) + t.alpha; }
  static Eigen::Vector2d E(double phi) { return {std::cos(phi), std::sin(phi)}; }
  static Eigen::Vector2d EPerp(double phi) { return {-std::sin(phi), std::cos(phi)}; }

  int n_;
  std::vector<Body> bodies_;
  Point tip_;
};

/// A deliberately non-symmetric robot (no com_offset = length / 2 coincidences, an
/// off-axis mount), so parameter mix-ups cannot cancel.
inline RobotParameters OddRobot(int num_links, double payload_mass) {
  RobotParameters p;
  p.base_mass = 430.0;
  p.base_inertia = 37.0;
  p.mount = Eigen::Vector2d(0.45, -0.2);
  p.links.clear();
  for (int i = 0; i < num_links; ++i) {
    LinkParameters l;
    l.length = 1.7 + 0.4 * i;
    l.mass = 21.0 + 6.0 * i;
    l.com_offset = 0.6 + 0.5 * i;
    l.inertia = 6.1 + 2.3 * i;
    p.links.push_back(l);
  }
  p.initial_joint_angles = Eigen::VectorXd::LinSpaced(num_links, 0.3, 1.1);
  p.payload_mass = payload_mass;
  p.payload_inertia = payload_mass > 0 ? 0.7 : 1e-6;
  return p;
}

}  // namespace iac::testing
