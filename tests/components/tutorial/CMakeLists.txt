sot_add_test(tutorial_test SOURCES pendulum_model_test.cpp tutorial_entities_test.cpp
             LINK sot_tutorial_static)
