#include "test_entities.hpp"

SOT_PLUGIN(solvertest) {
  using namespace sot::solver::test;
  registry.add<TestTask>("TestTask", "J qdot = b");
  registry.add<TestBounds>("TestBounds", "lo <= J qdot <= hi");
  registry.add<TestRobot>("TestRobot", "Integrates the control");
}
