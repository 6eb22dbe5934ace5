#include "blocks/trajectory/attitude_slerp.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/task_space.h"
#include "plant/model/coordinates.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

struct Attitude {
  Eigen::VectorXd q = Eigen::VectorXd(4), w = Eigen::VectorXd(3), w_dot = Eigen::VectorXd(3);
  Eigen::Quaterniond quaternion() const { return QuaternionFromWxyz(q); }
};

Attitude At(const AttitudeSlerp& slerp, const SegmentProgress& progress) {
  Attitude a;
  slerp.Evaluate(progress, a.q, a.w, a.w_dot);
  return a;
}

const Eigen::Quaterniond kStart(Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -2, 2) / 3.0));

TEST(AttitudeSlerp, TurnsAboutTheWorldAxisOnTheTimingLaw) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0, 0.6, 0.8);
  const Eigen::Quaterniond end = Eigen::AngleAxisd(0.5, axis) * kStart;
  const AttitudeSlerp slerp(WxyzFromQuaternion(kStart), WxyzFromQuaternion(end));
  EXPECT_NEAR(slerp.angle(), 0.5, 1e-15);
  EXPECT_LT((slerp.axis() - axis).norm(), 1e-15);
  // sigma = 0: the start to the bit; sigma = 1: the end.
  EXPECT_EQ(At(slerp, {0.0, 0.0, 0.0}).q, WxyzFromQuaternion(slerp.start()));
  EXPECT_LT(AttitudeError(At(slerp, {1.0, 0.0, 0.0}).quaternion(), end).norm(), 1e-15);
  // In between: Eigen's slerp, and w = sigma_dot theta a, dw/dt = sigma_ddot theta a.
  const Attitude a = At(slerp, {0.3, 2.0, -5.0});
  EXPECT_LT(AttitudeError(a.quaternion(), kStart.slerp(0.3, end)).norm(), 1e-15);
  EXPECT_LT((a.w - 2.0 * 0.5 * axis).norm(), 1e-15);
  EXPECT_LT((a.w_dot + 5.0 * 0.5 * axis).norm(), 1e-15);
}

TEST(AttitudeSlerp, TakesTheShortWayAndKeepsTheStartSign) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  // 250 deg about x is 110 deg about -x.
  const Eigen::Quaterniond end = Eigen::AngleAxisd(250.0 * M_PI / 180, axis) * kStart;
  const AttitudeSlerp slerp(WxyzFromQuaternion(kStart), WxyzFromQuaternion(end));
  EXPECT_NEAR(slerp.angle(), 110.0 * M_PI / 180, 1e-14);
  EXPECT_LT((slerp.axis() + axis).norm(), 1e-15);
  // It arrives at end or -end; end() is the one it arrives at.
  EXPECT_LT((At(slerp, {1.0, 0, 0}).q - WxyzFromQuaternion(slerp.end())).norm(), 1e-15);
  EXPECT_LT(AttitudeError(slerp.end(), end).norm(), 1e-15);
  // The same attitude with the other sign: no turn at all.
  const AttitudeSlerp same(WxyzFromQuaternion(kStart), -WxyzFromQuaternion(kStart));
  EXPECT_EQ(same.angle(), 0.0);
  EXPECT_EQ(same.axis(), Eigen::Vector3d::Zero());
  const Attitude a = At(same, {0.5, 1.0, 1.0});
  EXPECT_LT((a.q - WxyzFromQuaternion(kStart)).norm(), 1e-15);
  EXPECT_EQ(a.w.norm() + a.w_dot.norm(), 0.0);
  // A start with w < 0 is kept as given (the path's quaternion stays continuous).
  const AttitudeSlerp negative(-WxyzFromQuaternion(kStart), WxyzFromQuaternion(end));
  EXPECT_EQ(At(negative, {0.0, 0, 0}).q, -WxyzFromQuaternion(kStart));
  EXPECT_NEAR(negative.angle(), slerp.angle(), 1e-15);
}

TEST(AttitudeSlerp, RejectsNonUnitAndNonFiniteQuaternions) {
  const Eigen::Vector4d unit(1, 0, 0, 0);
  EXPECT_THAT([&] { AttitudeSlerp(Eigen::Vector4d(0, 0, 3, 4), unit); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("q_start must be a unit quaternion (w, x, y, z); its norm is 5")));
  EXPECT_THAT([&] { AttitudeSlerp(unit, Eigen::Vector4d(0, 0, 0, 0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("q_end must be a unit")));
  EXPECT_THAT([&] { AttitudeSlerp(unit, Eigen::Vector4d(NAN, 0, 0, 0)); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("q_end must be finite")));
  // Within 1e-6 of unit is accepted and normalized.
  const AttitudeSlerp nearly(Eigen::Vector4d(1.0 + 5e-7, 0, 0, 0), unit);
  EXPECT_EQ(nearly.start().w(), 1.0);
}

}  // namespace
}  // namespace iac
