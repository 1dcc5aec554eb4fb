// Proves the build set-up for Simbody: a target linking sot_simbody compiles against Debian's
// Simbody (built without NDEBUG) in an optimised build and computes correct dynamics.
#include <gtest/gtest.h>

#include <Simbody.h>
#include <cmath>

namespace {

// A point mass on a massless rod, hinged at the origin, swinging in the x-y plane under
// gravity along -y: theta'' = -(g / l) sin(theta), a closed form to check against.
TEST(SimbodySetup, PendulumAccelerationMatchesClosedForm) {
  constexpr double kMass = 2.0;
  constexpr double kLength = 0.7;
  constexpr double kGravity = 9.81;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, -kGravity, 0));
  SimTK::Body::Rigid body(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::Inertia(0)));
  SimTK::MobilizedBody::Pin pin(matter.Ground(), SimTK::Transform(), body,
                                SimTK::Transform(SimTK::Vec3(0, kLength, 0)));
  SimTK::State state = system.realizeTopology();
  for (double theta : {0.0, 0.3, -1.2, 2.5}) {
    pin.setOneQ(state, 0, theta);
    pin.setOneU(state, 0, 0.0);
    system.realize(state, SimTK::Stage::Acceleration);
    EXPECT_NEAR(pin.getOneUDot(state, 0), -(kGravity / kLength) * std::sin(theta), 1e-9)
        << "theta=" << theta;
  }
}

}  // namespace
