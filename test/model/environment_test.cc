// Tests of fluids, weights, buoyancy, masses and flow velocities (model/environment.h).

#include "seadyn/model/environment.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace seadyn::model {
namespace {

using physics::CircleArea;
using physics::MaterialLaw;

constexpr double kPi = 3.14159265358979323846;
// Table 8-1's units (in, lb, s): seawater 0.037 lb/in^3, air 0.0765 lb/ft^3.
constexpr double kWater = 0.037;
constexpr double kAir = 0.0765 / 1728.0;
constexpr double kGrav = 386.0;

model::Fluid MakeFluid(double surface, double gamma, double nu) {
  model::Fluid f;
  f.surface = surface;
  f.surface_given = true;
  f.specific_weight = gamma;
  f.viscosity = nu;
  return f;
}

// A model with gravity along `idir` (IDIR) and the given fluids.
model::Model MakeModel(int idir, std::vector<model::Fluid> fluids) {
  model::Model m;
  if (idir != 0) {
    m.flags.gravity.axis = std::abs(idir) - 1;
    m.flags.gravity.sign = idir > 0 ? 1 : -1;
    m.flags.gravity.acceleration = kGrav;
  }
  m.fluids = std::move(fluids);
  return m;
}

model::Material MakeMaterial(double g3, double diameter, int medium) {
  model::Material mat(*MaterialLaw::PowerLaw(1.92e5, 1.0, {}, nullptr));
  mat.weight = g3;
  mat.diameter = diameter;
  mat.fluid_index = medium;
  return mat;
}

// Table 8-1: IDIR = +2 (gravity acts in +Y, up is -Y), FLUI surface 0; the body hangs at
// Y = 3360 below the tow point at Y = 0: it is in the water.
TEST(EnvironmentFluids, Table81GravityPlusY) {
  model::Model one = MakeModel(2, {MakeFluid(0.0, kWater, 0.00252)});
  EXPECT_EQ(FluidIndexAt(one, Eigen::Vector3d(0, 3360, 0)), 0);
  EXPECT_EQ(FluidIndexAt(one, Eigen::Vector3d(0, -1e6, 0)), 0);  // one fluid: everywhere
  EXPECT_EQ(SurfaceHeight(one, 0), std::numeric_limits<double>::infinity());

  model::Model two = MakeModel(2, {MakeFluid(0.0, kWater, 0.00252), MakeFluid(0.0, kAir, 0.0242)});
  EXPECT_EQ(SurfaceHeight(two, 0), 0.0);
  EXPECT_EQ(FluidIndexAt(two, Eigen::Vector3d(0, 3360, 0)), 0);  // below the surface
  EXPECT_EQ(FluidIndexAt(two, Eigen::Vector3d(0, 0, 0)), 0);     // on it: the lower fluid
  EXPECT_EQ(FluidIndexAt(two, Eigen::Vector3d(0, -10, 0)), 1);   // above (Y < 0 is up)
  EXPECT_EQ(two.flags.gravity.Height(Eigen::Vector3d(0, 3360, 0)), -3360.0);
}

// Table 8-8 corrected to IDIR = -2 (+Y up), FLUI surface 14400.
TEST(EnvironmentFluids, Table88GravityMinusY) {
  model::Model m =
      MakeModel(-2, {MakeFluid(14400.0, 64.0, 1.3e-5), MakeFluid(0.0, 0.0765, 1.68e-4)});
  EXPECT_EQ(SurfaceHeight(m, 0), 14400.0);
  EXPECT_EQ(FluidIndexAt(m, Eigen::Vector3d(23000, 5700, 0)), 0);   // the anchor, in water
  EXPECT_EQ(FluidIndexAt(m, Eigen::Vector3d(29739, 14400, 0)), 0);  // payout point: surface
  EXPECT_EQ(FluidIndexAt(m, Eigen::Vector3d(0, 14500, 0)), 1);
  // As printed (IDIR = +2) the surface would be at height -14400: the anchor in the air.
  model::Model typo =
      MakeModel(2, {MakeFluid(14400.0, 64.0, 1.3e-5), MakeFluid(0.0, 0.0765, 1.68e-4)});
  EXPECT_EQ(FluidIndexAt(typo, Eigen::Vector3d(23000, 5700, 0)), 1);
  // Z axis with gravity in -Z.
  model::Model z = MakeModel(-3, {MakeFluid(-5.0, 64.0, 1.3e-5), MakeFluid(0, 0.0765, 1.68e-4)});
  EXPECT_EQ(FluidIndexAt(z, Eigen::Vector3d(0, 0, -6)), 0);
  EXPECT_EQ(FluidIndexAt(z, Eigen::Vector3d(0, 0, -4)), 1);
}

TEST(EnvironmentFluids, PropertiesAndNoFluid) {
  model::Model m = MakeModel(2, {MakeFluid(0.0, kWater, 0.00252)});
  const FluidState f = FluidOf(m, 0);
  EXPECT_TRUE(f.valid());
  EXPECT_EQ(f.index, 0);
  EXPECT_EQ(f.specific_weight, kWater);
  EXPECT_EQ(f.density, kWater / kGrav);
  EXPECT_EQ(f.viscosity, 0.00252);
  EXPECT_FALSE(FluidOf(m, 1).valid());
  EXPECT_EQ(FluidAt(m, Eigen::Vector3d(1, 2, 3)).index, 0);

  model::Model dry = MakeModel(2, {});
  EXPECT_EQ(FluidIndexAt(dry, Eigen::Vector3d::Zero()), -1);
  EXPECT_FALSE(FluidAt(dry, Eigen::Vector3d::Zero()).valid());
  EXPECT_EQ(FluidAt(dry, Eigen::Vector3d::Zero()).density, 0.0);
  EXPECT_EQ(SpecificWeight(dry, 0), 0.0);
}

// A line in water and the same line in air: w_j = G3 + (gamma_ref - gamma_j) pi d^2/4.
TEST(EnvironmentWeights, LineInWaterAndInAir) {
  model::Model m = MakeModel(2, {MakeFluid(0.0, kWater, 0.00252), MakeFluid(0.0, kAir, 0.02)});
  const model::Material cable = MakeMaterial(0.014112, 0.35, 0);  // G3 in water (table 8-1)
  const double area = kPi * 0.35 * 0.35 / 4.0;
  EXPECT_DOUBLE_EQ(CircleArea(0.35), area);
  EXPECT_EQ(LineWeightPerLength(m, cable, 0), 0.014112);
  // In air the water's buoyancy is gone: 0.014112 + (0.037 - 4.427e-5) * 0.0962113.
  EXPECT_DOUBLE_EQ(LineWeightPerLength(m, cable, 1), 0.014112 + (kWater - kAir) * area);
  EXPECT_NEAR(LineWeightPerLength(m, cable, 1), 0.0176676, 1e-7);
  // G3 given in air: in water it is lighter, and a light line floats (negative weight).
  const model::Material rope = MakeMaterial(0.002, 0.35, 1);
  EXPECT_DOUBLE_EQ(LineWeightPerLength(m, rope, 0), 0.002 - (kWater - kAir) * area);
  EXPECT_LT(LineWeightPerLength(m, rope, 0), 0.0);
  // No fluids: G3.
  EXPECT_EQ(LineWeightPerLength(MakeModel(2, {}), cable, 0), 0.014112);

  // The element's load: w_j l0 along gravity (+Y), in the element's own medium.
  m.materials.push_back(cable);
  model::Element e;
  e.material_index = 0;
  e.fluid_index = 1;
  const Eigen::Vector3d load = ElementGravityLoad(m, e, 336.0);
  EXPECT_EQ(load[0], 0.0);
  EXPECT_DOUBLE_EQ(load[1], 336.0 * (0.014112 + (kWater - kAir) * area));
  EXPECT_EQ(load[2], 0.0);
  // Masses: (G3 + gamma_ref A) / g; added mass CAMC rho_j A.
  EXPECT_DOUBLE_EQ(LineMassPerLength(m, cable), (0.014112 + kWater * area) / kGrav);
  EXPECT_DOUBLE_EQ(LineAddedMassPerLength(m, cable, 0), 1.0 * kWater / kGrav * area);
  EXPECT_EQ(LineMassPerLength(MakeModel(0, {}), cable), 0.0);  // no g: no mass (not NaN)
}

// Table 8-1's body: ADM = -580.9 (weight in seawater), DBU 12 in sphere.
TEST(EnvironmentWeights, BodyBuoyancy) {
  model::Model m = MakeModel(2, {MakeFluid(0.0, kWater, 0.00252), MakeFluid(0.0, kAir, 0.02)});
  model::Body sphere;
  sphere.buoyancy = -580.9;
  sphere.diameter = 12.0;
  sphere.fluid_index = 0;
  const double volume = kPi * 12.0 * 12.0 * 12.0 / 6.0;
  EXPECT_DOUBLE_EQ(BodyVolume(sphere), volume);
  EXPECT_EQ(BodyNetBuoyancy(m, sphere, 0), -580.9);
  EXPECT_DOUBLE_EQ(BodyNetBuoyancy(m, sphere, 1), -580.9 + (kAir - kWater) * volume);
  EXPECT_NEAR(BodyNetBuoyancy(m, sphere, 1), -614.336, 1e-3);
  // The load acts up (-Y here) by the net buoyancy: a weight pulls in +Y.
  EXPECT_EQ(BodyGravityLoad(m, sphere, 0), Eigen::Vector3d(0, 580.9, 0));
  EXPECT_DOUBLE_EQ(BodyMass(m, sphere), (kWater * volume + 580.9) / kGrav);
  EXPECT_DOUBLE_EQ(BodyAddedMass(m, sphere, 0), 0.5 * kWater / kGrav * volume);

  // A buoyant cylinder (BLEN 3, D 2) given in air, in water.
  model::Body can;
  can.buoyancy = 1.0;
  can.diameter = 2.0;
  can.length = 3.0;
  can.fluid_index = 1;
  can.added_mass_coefficient = 1.0;
  EXPECT_DOUBLE_EQ(BodyVolume(can), 3.0 * kPi);
  EXPECT_DOUBLE_EQ(BodyNetBuoyancy(m, can, 0), 1.0 + (kWater - kAir) * 3.0 * kPi);
  model::Model up_y = MakeModel(-2, m.fluids);
  EXPECT_DOUBLE_EQ(BodyGravityLoad(up_y, can, 0)[1], 1.0 + (kWater - kAir) * 3.0 * kPi);
  EXPECT_EQ(BodyNetBuoyancy(MakeModel(2, {}), can, 0), 1.0);
}

TEST(EnvironmentFlow, UniformAndUserFields) {
  model::Model m = MakeModel(2, {});
  model::FlowField uniform;
  uniform.number = 1;
  uniform.code = 1;
  uniform.parameters[0] = 212.8;
  uniform.parameters[2] = -4.0;
  Eigen::Vector3d v;
  std::string why;
  EXPECT_TRUE(CheckFlowField(uniform, nullptr, &why));
  ASSERT_TRUE(FlowVelocity(uniform, Eigen::Vector3d(5, 6, 7), 3.0, 0.5, nullptr, &v));
  EXPECT_EQ(v, Eigen::Vector3d(106.4, 0.0, -2.0));

  model::FlowField shear;
  shear.number = 2;
  shear.code = -3;
  shear.parameters[0] = 2.0;
  EXPECT_FALSE(CheckFlowField(shear, nullptr, &why));
  EXPECT_EQ(why, "FLOW field 2 has code -3: user flow field 3 (CURU) is not defined");
  EXPECT_FALSE(FlowVelocity(shear, Eigen::Vector3d::Zero(), 0.0, 1.0, nullptr, &v, &why));
  EXPECT_EQ(why, "FLOW field 2 has code -3: user flow field 3 (CURU) is not defined");

  UserModels models;
  models.AddFlow({3, {"P1*Y", "T", "0"}});
  EXPECT_TRUE(CheckFlowField(shear, &models, &why));
  auto eval = UserModelEvaluator::Create(models);
  ASSERT_TRUE(FlowVelocity(shear, Eigen::Vector3d(0, 10, 0), 4.0, 2.0, eval.get(), &v));
  EXPECT_EQ(v, Eigen::Vector3d(40.0, 8.0, 0.0));

  model::FlowField bad;
  bad.number = 4;
  bad.code = 2;
  EXPECT_FALSE(FlowVelocity(bad, Eigen::Vector3d::Zero(), 0.0, 1.0, eval.get(), &v, &why));
  EXPECT_EQ(why,
            "FLOW field 4 has code 2: no such built-in flow field (code 1, the uniform field, "
            "is the only one)");
  EXPECT_EQ(v, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace seadyn::model
