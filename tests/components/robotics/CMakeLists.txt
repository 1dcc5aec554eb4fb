# Tests of the robotics library (SO(3), SE(3), joint models, checks).
sot_add_test(robotics_test SOURCES lie_test.cpp checks_test.cpp LINK sot_robotics)
