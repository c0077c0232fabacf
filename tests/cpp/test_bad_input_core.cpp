#include <gtest/gtest.h>

#include "expect_outcome.hpp"

#include <cmath>
#include <limits>

#include "snakeplan/enum_names.hpp"
#include "snakeplan/motion.hpp"

using namespace snakeplan;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

using test_support::expect_error;
}  // namespace

TEST(BadInputCore, ManipulatorFieldsAreNamed) {
  Manipulator a;
  a.num_links = 0;
  expect_error(validate(a), Status::ErrorInvalidLinkCount, "num_links");
  a = Manipulator{};
  a.link_length = 0;
  expect_error(validate(a), Status::ErrorInvalidLinkLength, "link_length");
  a.link_length = kNaN;
  expect_error(validate(a), Status::ErrorNonFinite, "link_length");
  a = Manipulator{};
  a.diameter = -4;
  expect_error(validate(a), Status::ErrorInvalidDiameter, "diameter");
  a = Manipulator{};
  a.theta_max = 0;
  expect_error(validate(a), Status::ErrorInvalidThetaMax, "theta_max");
  a.theta_max = kPi;
  expect_error(validate(a), Status::ErrorInvalidThetaMax, "theta_max");
  a.theta_max = kInf;
  expect_error(validate(a), Status::ErrorNonFinite, "theta_max");
  a = Manipulator{};
  a.feed_limit = kNaN;
  expect_error(validate(a), Status::ErrorNonFinite, "feed_limit");
  EXPECT_TRUE(validate(Manipulator{}).ok());
}

TEST(BadInputCore, MotionRejectsBadPeriodAndInfiniteControlPoints) {
  const BezierCurve arch{{Vec3(0, 0, 0), Vec3(0, 0, 25), Vec3(50, 30, 0)}};
  GuidePath path;
  Motion motion;
  expect_error(compute_motion(BezierChain{{arch}}, Manipulator{}, GuideOptions{}, 0.0, &path, &motion),
               Status::ErrorInvalidParameter, "period");
  const BezierCurve inf{{Vec3(0, 0, 0), Vec3(0, kInf, 25), Vec3(50, 30, 0)}};
  expect_error(compute_motion(BezierChain{{inf}}, Manipulator{}, GuideOptions{}, 1.0, &path, &motion),
               Status::ErrorNonFinite, "control point 1");
  GuideOptions spacing;
  spacing.max_spacing = -1;
  expect_error(compute_motion(BezierChain{{arch}}, Manipulator{}, spacing, 1.0, &path, &motion),
               Status::ErrorInvalidParameter, "max_spacing");
}

TEST(BadInputCore, PathTooShortForTheArmIsReportedNotCrashed) {
  GuidePath path;
  ASSERT_TRUE(guide_path_from_polyline({Vec3(0, 0, 0), Vec3(0, 0, 5)}, &path).ok());
  Motion motion;
  expect_error(compute_motion(path, Manipulator{}, 1.0, &motion), Status::ErrorPathTooShort, "shorter than the arm");
}

TEST(BadInputCore, EveryStatusHasAName) {
  for (Status s : {Status::Ok, Status::Finished, Status::ErrorNonFinite, Status::ErrorPathTooShort,
                   Status::ErrorCapacityExceeded, Status::ErrorDegeneratePath})
    EXPECT_STRNE(status_name(s), "unknown status");
  for (const EnumName<Status>& entry : kStatusNames) {  // the table read both ways
    Status back = Status::Ok;
    ASSERT_TRUE(parse_name(kStatusNames, status_name(entry.value), "status", &back).ok()) << entry.name;
    EXPECT_EQ(back, entry.value);
  }
  EXPECT_STREQ(status_name(static_cast<Status>(-999)), "unknown status");
}
