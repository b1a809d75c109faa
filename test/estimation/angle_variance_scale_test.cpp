#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/estimation/external_perception.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace pe_rrtstar {
namespace {

// n contacts whose Surf-Plane angles err by N(0, true_sd²) while claiming reported_sd², and
// whose Pro-Planes err by N(0, pro_sd²) and say so.
struct Contacts {
  std::vector<SurfPlane> surf;
  std::vector<PlaneEstimate> pro;
};

Contacts contacts(std::size_t n, double true_sd, double reported_sd, double pro_sd, std::uint64_t seed) {
  Contacts c;
  for (std::size_t i = 0; i < n; ++i) {
    const double roll = 0.1 * test::gaussian(seed), pitch = 0.2 * test::gaussian(seed);  // the ground's
    SurfPlane s;
    s.status = SurfPlaneStatus::kOk;
    s.roll = roll + true_sd * test::gaussian(seed);
    s.pitch = pitch + 2.0 * true_sd * test::gaussian(seed);  // pitch twice as far off
    s.var_roll = s.var_pitch = reported_sd * reported_sd;
    c.surf.push_back(s);
    PlaneEstimate p;
    p.roll = roll + pro_sd * test::gaussian(seed);
    p.pitch = pitch + pro_sd * test::gaussian(seed);
    p.var_roll = p.var_pitch = pro_sd * pro_sd;
    c.pro.push_back(p);
  }
  return c;
}

TEST(AngleVarianceScale, MeasuresHowMuchTheSurfPlaneUnderstatesItsError) {
  const Contacts c = contacts(4000, 0.06, 0.02, 0.02, 5);
  const AngleVarianceScale s = measureAngleVarianceScale(c.surf, c.pro);
  EXPECT_EQ(s.contacts, 4000u);
  EXPECT_NEAR(s.roll, 9.0, 9.0 * 0.1);    // (0.06 / 0.02)²; the Pro-Plane's share is removed
  EXPECT_NEAR(s.pitch, 36.0, 36.0 * 0.1);  // (0.12 / 0.02)²
}

TEST(AngleVarianceScale, NeverBelowOneAndNeutralWithoutEvidence) {
  const Contacts honest = contacts(4000, 0.01, 0.05, 0.01, 7);  // claims more than it errs
  const AngleVarianceScale s = measureAngleVarianceScale(honest.surf, honest.pro);
  EXPECT_EQ(s.roll, 1.0);
  EXPECT_EQ(s.pitch, 1.0);

  Contacts few = contacts(9, 0.06, 0.02, 0.02, 9);
  EXPECT_EQ(measureAngleVarianceScale(few.surf, few.pro).contacts, 0u);  // fewer than 10
  EXPECT_EQ(measureAngleVarianceScale(few.surf, few.pro).roll, 1.0);
  few.surf[0].status = SurfPlaneStatus::kTooFewPoints;  // skipped: 8 usable of 9
  EXPECT_EQ(measureAngleVarianceScale(few.surf, few.pro, 8).contacts, 8u);

  Contacts zero = contacts(50, 0.06, 0.0, 0.02, 11);  // no reported variance to scale
  EXPECT_EQ(measureAngleVarianceScale(zero.surf, zero.pro).roll, 1.0);

  few.pro.pop_back();
  EXPECT_THROW(measureAngleVarianceScale(few.surf, few.pro), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
