#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace iac {

/// The (q, v) a plant's per-context workspace was last realized at, so that a new context
/// epoch at the same numbers realizes nothing again (the same numbers give the same
/// results). stamp() names the (q, v) kept: it changes with every Keep.
class RealizedState {
 public:
  /// Whether (q, v) differ from those kept, or none are.
  bool Differs(const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v) const {
    return !kept_ || (q_.array() != q.array()).any() || (v_.array() != v.array()).any();
  }
  /// Keeps (q, v) as realized, under a new stamp (no allocation after the first).
  void Keep(const Eigen::Ref<const Eigen::VectorXd>& q,
            const Eigen::Ref<const Eigen::VectorXd>& v) {
    q_ = q;
    v_ = v;
    kept_ = true;
    ++stamp_;
  }
  /// Forgets them (the workspace changed under them, or is being changed): Differs is true.
  void Forget() { kept_ = false; }

  std::uint64_t stamp() const { return stamp_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }

 private:
  Eigen::VectorXd q_, v_;
  bool kept_ = false;
  std::uint64_t stamp_ = 0;
};

}  // namespace iac
