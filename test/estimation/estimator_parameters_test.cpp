#include "pe_rrtstar/estimation/estimator_parameters.h"

#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

namespace pe_rrtstar {
namespace {

TEST(EstimatorParameters, EveryNameRoundTrips) {
  const auto described = EstimatorParameters::describe();
  for (const char* required : {"plane_radius", "h_crit", "s_crit", "eps_crit", "alpha_slope", "alpha_uncertainty",
                               "alpha_height", "mu", "kappa_roll", "kappa_pitch", "base_height", "training_size",
                               "training_spacing"}) {
    EXPECT_TRUE(std::any_of(described.begin(), described.end(), [&](const auto& d) { return d.first == required; }))
        << required;
  }
  EstimatorParameters p;
  for (const auto& [name, description] : described) {
    EXPECT_FALSE(description.empty()) << name;
    EstimatorParameters q;
    q.set(name, p.get(name));
    EXPECT_EQ(q.get(name), p.get(name)) << name;
  }
}

TEST(EstimatorParameters, SetByNameReachesTheField) {
  EstimatorParameters p;
  p.set("plane_radius", "0.2");
  p.set("base_height", "0.3");
  p.set("training_size", "150");
  p.set("mode", "pf");
  p.set("h_crit", "1e-1");
  p.set("calibrate_angles", "on");
  EXPECT_DOUBLE_EQ(p.surf.radius, 0.2);
  EXPECT_DOUBLE_EQ(p.base_height, 0.3);
  EXPECT_EQ(p.training.capacity, 150u);
  EXPECT_EQ(p.mode, EstimatorMode::kPf);
  EXPECT_DOUBLE_EQ(p.traversability.h_crit, 0.1);
  EXPECT_TRUE(p.calibrate_angles);
  p.set("calibrate_angles", "0");
  EXPECT_FALSE(p.calibrate_angles);
  p.set("tilt_trend", "off");
  EXPECT_FALSE(p.tilt_trend);
  p.set("refine_sigmas", "3");
  EXPECT_DOUBLE_EQ(p.surf.refine_sigmas, 3.0);
  p.set("tilt_radius_factor", "2");
  EXPECT_DOUBLE_EQ(p.surf.tilt_radius_factor, 2.0);
  p.set("floor_window", "0");
  EXPECT_DOUBLE_EQ(p.surf.floor_window, 0.0);
  p.set("rigid_height", "inf");  // every column kept
  EXPECT_EQ(p.surf.rigid_height, INFINITY);
  p.set("ring_tilt", "0");
  EXPECT_FALSE(p.ring_tilt);
  p.set("ring_tilt_slope", "0.3");
  EXPECT_DOUBLE_EQ(p.ring_tilt_slope, 0.3);
  p.set("ring_tilt_roughness", "0.05");
  EXPECT_DOUBLE_EQ(p.ring_tilt_roughness, 0.05);
  p.set("angle_gate", "0");
  EXPECT_DOUBLE_EQ(p.angle_gate, 0.0);
  p.set("angle_gate", "4.5");
  EXPECT_DOUBLE_EQ(p.angle_gate, 4.5);
  EXPECT_NO_THROW(p.validate());
}

TEST(EstimatorParameters, UnknownNamesAndBadValuesAreClearErrors) {
  EstimatorParameters p;
  try {
    p.set("plane_radus", "0.2");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'plane_radus'"), std::string::npos);
    EXPECT_NE(what.find("plane_radius"), std::string::npos) << "lists the known names";
  }
  EXPECT_THROW(p.set("plane_radius", "wide"), InputError);
  EXPECT_THROW(p.set("plane_radius", "0.2m"), InputError);
  EXPECT_THROW(p.set("training_size", "1.5"), InputError);
  EXPECT_THROW(p.set("training_size", "-3"), InputError);
  EXPECT_THROW(p.set("mode", "magic"), InputError);
  EXPECT_THROW(p.set("calibrate_angles", "2"), InputError);
  EXPECT_THROW(p.set("tilt_trend", "yes"), InputError);
  EXPECT_THROW(p.set("ring_tilt", "2"), InputError);
  EXPECT_THROW(p.get("nope"), InputError);
}

TEST(EstimatorParameters, ValidateRejectsOutOfRangeValues) {
  EstimatorParameters p;
  EXPECT_NO_THROW(p.validate());
  p.set("plane_radius", "-0.15");
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.set("alpha_slope", "0.9");
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.set("base_height", "-1");
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.set("training_size", "0");
  EXPECT_THROW(p.validate(), InputError);
  p = {};
  p.set("refine_sigmas", "-2.5");
  EXPECT_THROW(p.validate(), InputError);
  // Rejected by validate(), with the name in the message.
  for (const auto& [name, value] : {std::pair<std::string, std::string>{"tilt_radius_factor", "0.5"},
                                    {"rigid_height", "0"},
                                    {"ring_tilt_slope", "2"},
                                    {"ring_tilt_slope", "nan"},
                                    {"ring_tilt_roughness", "-0.01"},
                                    {"ring_tilt_roughness", "inf"},
                                    {"angle_gate", "-1"},
                                    {"angle_gate", "inf"},
                                    {"angle_gate", "nan"},
                                    {"coarse_map_tilt_radius", "-0.2"},
                                    {"coarse_map_tilt_radius", "inf"}}) {
    p = {};
    p.set(name, value);
    try {
      p.validate();
      ADD_FAILURE() << name << " " << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

// The tilt disc's floor: none on a map no coarser than 2 cm (the factor alone sets the
// disc there, as before the floor), then the radius of equal tilt noise, which grows as the
// square root of the cell; 0 turns it off. The Surf-Plane options take the wider of the two.
TEST(EstimatorParameters, TheTiltDiscWidensOnACoarseMapOnly) {
  EstimatorParameters p;
  EXPECT_EQ(p.minTiltRadius(), 0.0);  // 2 cm, the default
  p.map_resolution = 0.01;
  EXPECT_EQ(p.minTiltRadius(), 0.0);
  p.map_resolution = 0.05;
  EXPECT_NEAR(p.minTiltRadius(), 0.225 * std::sqrt(2.5), 1e-12);  // 0.356 m: 7.1 cells
  p.map_resolution = 0.08;
  EXPECT_NEAR(p.minTiltRadius(), 0.45, 1e-12);  // four times the cell, twice the radius
  p.set("coarse_map_tilt_radius", "0.3");
  EXPECT_NEAR(p.minTiltRadius(), 0.6, 1e-12);
  p.set("coarse_map_tilt_radius", "0");
  EXPECT_EQ(p.minTiltRadius(), 0.0);

  SurfPlaneOptions surf;
  EXPECT_DOUBLE_EQ(surf.tiltRadius(), 1.5 * 0.15);
  surf.min_tilt_radius = 0.4;
  EXPECT_DOUBLE_EQ(surf.tiltRadius(), 0.4);
  surf.min_tilt_radius = 0.1;  // narrower than the factor's disc: no effect
  EXPECT_DOUBLE_EQ(surf.tiltRadius(), 1.5 * 0.15);
}

}  // namespace
}  // namespace pe_rrtstar
