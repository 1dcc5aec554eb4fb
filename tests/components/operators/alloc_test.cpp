// Every operator type of the plugin in one deployment fed by sources that change at every tick:
// once sizes are known a tick allocates nothing. The same graph proves that every registered
// type is documented and used here, and that its export reloads.
#include <set>
#include <sot/deployment.hpp>
#include <sot/runtime.hpp>

#include "../../rt/alloc_counter.hpp"
#include "operators_test_support.hpp"

namespace sot::test {
namespace {

// Sources: w6 (6-vector), w3 (3-vector), wm (3x3 matrix), wbig (30x30 matrix).
const char* const kDescriptor = R"({
  "name": "all_operators", "period": 0.001, "plugins": ["operators", "optest"],
  "entities": [
    {"name": "w6", "type": "Wave", "params": {"omega": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]}},
    {"name": "w3", "type": "Wave", "params": {"omega": [0.7, 0.8, 0.9]}},
    {"name": "wm", "type": "Wave"},
    {"name": "wbig", "type": "Wave", "params": {"rows": 30, "cols": 30}},
    {"name": "sel", "type": "Selec_of_vector", "params": {"ranges": [[0, 2], [4, 6]]}},
    {"name": "selm", "type": "Selec_of_matrix", "params": {"rows": [0, 2], "cols": [1, 3]}},
    {"name": "selc", "type": "Selec_column_of_matrix", "params": {"rows": [1, 3], "column": 2}},
    {"name": "comp", "type": "Component_of_vector", "params": {"index": 3}},
    {"name": "stack", "type": "Stack_of_vector", "params": {"n": 3}},
    {"name": "add", "type": "Add_of_vector", "params": {"coeffs": [1, -2]}},
    {"name": "addd", "type": "Add_of_double"},
    {"name": "mul", "type": "Multiply_of_matrix", "params": {"n": 3}},
    {"name": "mulbig", "type": "Multiply_of_matrix", "params": {"n": 3}},
    {"name": "mulh", "type": "Multiply_of_matrixHomo"},
    {"name": "dv", "type": "Multiply_double_vector"},
    {"name": "mv", "type": "Multiply_matrix_vector"},
    {"name": "sub", "type": "Substract_of_vector"},
    {"name": "rpyToH", "type": "PoseRollPitchYawToMatrixHomo"},
    {"name": "hToRpy", "type": "MatrixHomoToPoseRollPitchYaw"},
    {"name": "hToQ", "type": "MatrixHomoToPoseQuaternion"},
    {"name": "qToH", "type": "PoseQuaternionToMatrixHomo"},
    {"name": "hToU", "type": "MatrixHomoToPoseUTheta"},
    {"name": "uToH", "type": "PoseUThetaToMatrixHomo"},
    {"name": "rpyToU", "type": "PoseRollPitchYawToPoseUTheta"},
    {"name": "hToP", "type": "MatrixHomoToPose"},
    {"name": "hToR", "type": "HomoToRotation"},
    {"name": "inv", "type": "Inverse_of_matrixHomo"},
    {"name": "rToRpy", "type": "MatrixToRPY"},
    {"name": "rpyToR", "type": "RPYToMatrix"},
    {"name": "rToQ", "type": "MatrixToQuaternion"},
    {"name": "qToR", "type": "QuaternionToMatrix"},
    {"name": "rToU", "type": "MatrixToUTheta"},
    {"name": "uToQ", "type": "UThetaToQuaternion"},
    {"name": "rpyToQ", "type": "RPYToQuaternion"},
    {"name": "qToRpy", "type": "QuaternionToRPY"},
    {"name": "jl", "type": "JointLimitator", "params": {"dt": 0.001}},
    {"name": "integ", "type": "Integrator", "params": {"initial": [0, 0, 0, 0, 0, 0]}},
    {"name": "der", "type": "Derivator"},
    {"name": "osc", "type": "Oscillator", "params": {"amplitude": [1, 2], "omega": 3}}
  ],
  "plugs": [
    {"from": "w6.value", "to": "sel.sin"}, {"from": "wm.matrix", "to": "selm.sin"},
    {"from": "wm.matrix", "to": "selc.sin"}, {"from": "w6.value", "to": "comp.sin"},
    {"from": "w6.value", "to": "stack.sin1"}, {"from": "sel.sout", "to": "stack.sin2"},
    {"from": "w3.value", "to": "stack.sin3"},
    {"from": "w6.value", "to": "add.sin0"}, {"from": "integ.sout", "to": "add.sin1"},
    {"from": "comp.sout", "to": "addd.sin0"}, {"from": "comp.sout", "to": "addd.sin1"},
    {"from": "wm.matrix", "to": "mul.sin0"}, {"from": "hToR.sout", "to": "mul.sin1"},
    {"from": "wm.matrix", "to": "mul.sin2"},
    {"from": "wbig.matrix", "to": "mulbig.sin0"}, {"from": "wbig.matrix", "to": "mulbig.sin1"},
    {"from": "wbig.matrix", "to": "mulbig.sin2"},
    {"from": "rpyToH.sout", "to": "mulh.sin0"}, {"from": "inv.sout", "to": "mulh.sin1"},
    {"from": "comp.sout", "to": "dv.sin1"}, {"from": "w6.value", "to": "dv.sin2"},
    {"from": "wm.matrix", "to": "mv.sin1"}, {"from": "w3.value", "to": "mv.sin2"},
    {"from": "w6.value", "to": "sub.sin1"}, {"from": "der.sout", "to": "sub.sin2"},
    {"from": "w6.value", "to": "rpyToH.sin"}, {"from": "rpyToH.sout", "to": "hToRpy.sin"},
    {"from": "rpyToH.sout", "to": "hToQ.sin"}, {"from": "hToQ.sout", "to": "qToH.sin"},
    {"from": "rpyToH.sout", "to": "hToU.sin"}, {"from": "hToU.sout", "to": "uToH.sin"},
    {"from": "w6.value", "to": "rpyToU.sin"}, {"from": "rpyToH.sout", "to": "hToP.sin"},
    {"from": "rpyToH.sout", "to": "hToR.sin"}, {"from": "rpyToH.sout", "to": "inv.sin"},
    {"from": "hToR.sout", "to": "rToRpy.sin"}, {"from": "rToRpy.sout", "to": "rpyToR.sin"},
    {"from": "hToR.sout", "to": "rToQ.sin"}, {"from": "rToQ.sout", "to": "qToR.sin"},
    {"from": "hToR.sout", "to": "rToU.sin"}, {"from": "rToU.sout", "to": "uToQ.sin"},
    {"from": "w3.value", "to": "rpyToQ.sin"}, {"from": "rToQ.sout", "to": "qToRpy.sin"},
    {"from": "w6.value", "to": "jl.joint"}, {"from": "w6.value", "to": "jl.controlIN"},
    {"from": "w6.value", "to": "integ.sin"}, {"from": "w6.value", "to": "der.sin"}
  ],
  "set": {"jl.upperJl": [0.5, 0.5, 0.5, 0.5, 0.5, 0.5],
          "jl.lowerJl": [-0.5, -0.5, -0.5, -0.5, -0.5, -0.5]},
  "evaluate": ["selm.sout", "selc.sout", "stack.sout", "add.sout", "addd.sout", "mul.sout",
               "mulbig.sout", "mulh.sout", "dv.sout", "mv.sout", "sub.sout", "hToRpy.sout",
               "qToH.sout", "uToH.sout", "rpyToU.sout", "hToP.sout", "rpyToR.sout", "qToR.sout",
               "uToQ.sout", "rpyToQ.sout", "qToRpy.sout", "jl.control"]
})";

class AllOperators : public ::testing::Test {
 protected:
  AllOperators() {
    addTestPlugins(plugins_);
    graph_ = loader_.loadText(kDescriptor, "all_operators.json", "");
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_};
  std::unique_ptr<Graph> graph_;
};

TEST_F(AllOperators, NoTickAllocatesOnceSizesAreKnown) {
  Scheduler& s = graph_->scheduler;
  for (Time t = 0; t < 3; ++t) ASSERT_TRUE(s.tick(t, graph_->period)) << s.fault();
  bool ok = true;
  const AllocWindow window;
  for (Time t = 3; t < 203; ++t) ok = s.tick(t, graph_->period) && ok;
  const AllocCount d = window.delta();
  ASSERT_TRUE(ok) << s.fault();
  EXPECT_EQ(d.news, 0u);
  EXPECT_EQ(d.deletes, 0u);
  if (mallocCounted()) {
    EXPECT_EQ(d.mallocs, 0u);
    EXPECT_EQ(d.frees, 0u);
  }
  // Every output of every operator was recomputed at the last tick: each of them was measured.
  for (const Entity* e : graph_->pool.entities()) {
    if (e->className() == "Wave") continue;  // sources whose unused outputs are never read
    for (const SignalBase* sig : e->signals()) {
      if (sig->direction() == Direction::Out && sig->status() == SignalStatus::Computed) {
        EXPECT_EQ(sig->time(), 202) << sig->fullName();
      }
    }
  }
}

TEST_F(AllOperators, EveryTypeIsDocumentedUsedHereAndReloadsFromItsExport) {
  std::set<std::string> used;
  for (const Entity* e : graph_->pool.entities()) used.insert(e->className());
  int types = 0;
  for (const FactoryEntry& entry : factory_.list()) {
    if (entry.plugin != "operators") continue;
    ++types;
    EXPECT_FALSE(entry.doc.empty()) << entry.type;
    EXPECT_EQ(used.count(entry.type), 1u) << entry.type << " is not in the allocation test";
  }
  EXPECT_EQ(types, 34);
  for (Time t = 0; t < 5; ++t) ASSERT_TRUE(graph_->scheduler.tick(t, graph_->period));
  const std::string text = exportDescriptor(*graph_, factory_);
  auto again = loader_.loadText(text, "export.json", "");
  for (const char* name : {"sel", "selm", "selc", "comp", "stack", "add", "mul", "jl", "integ"}) {
    EXPECT_EQ(again->pool.entity(name).currentParams().values(),
              graph_->pool.entity(name).currentParams().values())
        << name;
  }
}

}  // namespace
}  // namespace sot::test
