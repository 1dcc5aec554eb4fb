#include "dynamic_entity.hpp"

#include <functional>
#include <limits>
#include <sot/error.hpp>
#include <sstream>

namespace sot::dynamics {

struct Dynamic::OpPoint {
  OpPoint(Dynamic& owner, const std::string& name, const Frame& f)
      : frame(f),
        pose(&owner, name,
             [this, &owner](Homogeneous& m, Time t) {
               owner.kinematics_(t);
               m = owner.engine_->framePose(frame).matrix();
             },
             {&owner.kinematics_}),
        jacobian(&owner, "J" + name, jacobianFunction(owner, JacobianFrame::Local),
                 {&owner.kinematics_}),
        worldJacobian(&owner, "J" + name + "_world",
                      jacobianFunction(owner, JacobianFrame::WorldAligned), {&owner.kinematics_}) {
    pose.addRole("pose").setProperty("frame", f.name);
  }

  std::function<void(Matrix&, Time)> jacobianFunction(Dynamic& owner, JacobianFrame reference) {
    return [this, &owner, reference](Matrix& j, Time t) {
      owner.kinematics_(t);
      j.resize(6, owner.model_->nv);
      owner.engine_->frameJacobian(frame, reference, j);
    };
  }

  Frame frame;
  Output<Homogeneous> pose;
  Output<Matrix> jacobian;
  Output<Matrix> worldJacobian;
};

Dynamic::Dynamic(const std::string& name)
    : Entity(name),
      com_(this, "com",
           [this](Vector& c, Time t) {
             kinematics_(t);
             c = engine_->centerOfMass();
           },
           {&kinematics_}),
      jcom_(this, "Jcom",
            [this](Matrix& j, Time t) {
              kinematics_(t);
              j.resize(3, model_->nv);
              engine_->comJacobian(j);
            },
            {&kinematics_}),
      inertia_(this, "inertia",
               [this](Matrix& m, Time t) {
                 kinematics_(t);
                 m.resize(model_->nv, model_->nv);
                 engine_->massMatrix(m);
               },
               {&kinematics_}),
      dynamicDrift_(this, "dynamicDrift",
                    [this](Vector& b, Time t) {
                      kinematics_(t);
                      const Vector& v = velocity_(t);
                      if (!sizeFits(velocity_, v)) return;
                      b.resize(model_->nv);
                      engine_->inverseDynamics(v, zero_, b);
                    },
                    {&kinematics_, &velocity_}),
      gravityTorque_(this, "gravityTorque",
                     [this](Vector& g, Time t) {
                       kinematics_(t);
                       g.resize(model_->nv);
                       engine_->inverseDynamics(zero_, zero_, g);
                     },
                     {&kinematics_}),
      momenta_(this, "momenta",
               [this](Vector& h, Time t) {
                 kinematics_(t);
                 const Vector& v = velocity_(t);
                 if (!sizeFits(velocity_, v)) return;
                 h = engine_->centroidalMomentum(v);
               },
               {&kinematics_, &velocity_}),
      jmomenta_(this, "Jmomenta",
                [this](Matrix& a, Time t) {
                  kinematics_(t);
                  a.resize(6, model_->nv);
                  engine_->centroidalMatrix(a);
                },
                {&kinematics_}),
      zmp_(this, "zmp", [this](Vector& p, Time t) { zmp(p, t); },
           {&kinematics_, &velocity_, &acceleration_}) {
  addCommand("createOpPoint", "Create op-point NAME on URDF link or joint FRAME",
             [this](const std::string& n, const std::string& f) { createOpPoint(n, f); });
  addCommand("getJointNames", "Joint names in the order of q", [this] {
    ValueList names;
    for (const auto& n : model_->jointNames()) names.emplace_back(n);
    return names;
  }).setReadOnly();
  addCommand("getDimension", "Size of q and v (nv)", [this] {
    return static_cast<std::int64_t>(model_->nv);
  }).setReadOnly();
  addCommand("getUrdf", "The URDF text the model was read from (for viewers)", [this] {
    return urdfText_;
  }).setReadOnly();
  addCommand("displayModel", "Bodies, joints and frames of the model", [this] {
    return displayModel();
  }).setReadOnly();
  // For viewers: the model, its configuration and what to draw of it (docs/protocol.md).
  addRole("robot_model");
  setProperty("urdf_command", "getUrdf");
  setProperty("joint_names_command", "getJointNames");
  position_.addRole("configuration");
  com_.addRole("com");
}

Dynamic::~Dynamic() = default;

ParamSchema Dynamic::paramSchema() {
  ParamSchema s;
  s.add("urdf", ParamType::Path, "The robot's URDF file").mandatory();
  s.add("floating_base", ParamType::Bool, "Prepend a free flyer (x, y, z, roll, pitch, yaw)")
      .byDefault(false);
  s.add("op_points", ParamType::StringMap, "Op-points: NAME -> URDF link or joint");
  s.add("strict", ParamType::Bool,
        "Refuse inertias that break the triangle inequality and moving links without mass, "
        "instead of loading them with a warning")
      .byDefault(false);
  return s;
}

void Dynamic::configure(const Params& params) {
  ModelOptions o;
  o.floatingBase = params.getBool("floating_base");
  o.strict = params.has("strict") && params.getBool("strict");
  const std::string urdf = params.getString("urdf");
  urdfText_ = readUrdfFile(urdf);
  model_ = std::make_shared<const RobotModel>(parseUrdf(urdfText_, urdf, o));
  for (const std::string& w : model_->warnings) addWarning(urdf + ": " + w);
  engine_ = makeEngine(model_, urdf);
  zero_ = Vector::Zero(model_->nv);
  tau_ = Vector::Zero(model_->nv);
  lowerJl_.write(model_->lowerJl, kNever);
  upperJl_.write(model_->upperJl, kNever);
  upperVl_.write(model_->upperVl, kNever);
  upperTl_.write(model_->upperTl, kNever);
  if (params.has("op_points")) {
    for (const auto& [name, frame] : params.getStringMap("op_points")) createOpPoint(name, frame);
  }
}

void Dynamic::createOpPoint(const std::string& name, const std::string& frame) {
  if (!model_) throw Error(ErrorCode::InvalidArgument, "no model yet: give the urdf param first");
  const Frame* f = model_->findFrame(frame);
  if (f == nullptr) {
    throw Error(ErrorCode::NotFound,
                "op-point " + name + ": the model has no link or joint \"" + frame + "\"");
  }
  if (findSignal(name) != nullptr || findSignal("J" + name) != nullptr) {
    throw Error(ErrorCode::AlreadyExists, "op-point " + name + " exists already");
  }
  opPoints_.emplace(name, std::make_unique<OpPoint>(*this, name, *f));
}

bool Dynamic::sizeFits(const Input<Vector>& in, const Vector& v) {
  if (v.size() == model_->nv) return true;
  reportFault(&in, ErrorCode::InvalidArgument, "size %lld, expected %d (nv)",
              static_cast<long long>(v.size()), model_->nv);
  return false;
}

void Dynamic::validate(ValidationContext& ctx) const {
  if (!model_) return;
  for (const Input<Vector>* in : {&position_, &velocity_, &acceleration_}) {
    const Vector* v = ValidationContext::known(*in);
    if (v != nullptr && v->size() != model_->nv) {
      ctx.fail(*in, "has size " + std::to_string(v->size()) + ", expected " +
                        std::to_string(model_->nv) + " (nv)");
    }
  }
}

std::unique_ptr<Engine> Dynamic::makeEngine(std::shared_ptr<const RobotModel> model,
                                            const std::string& /*urdf*/) {
  return makeNativeEngine(std::move(model));
}

void Dynamic::kinematics(std::int64_t& stamp, Time t) {
  const Vector& q = position_(t);
  if (!sizeFits(position_, q)) return;
  if (!q.allFinite()) {
    reportFault(&position_, ErrorCode::InvalidArgument, "is not finite");
    return;
  }
  engine_->setPosition(q);
  ++stamp;
}

void Dynamic::zmp(Vector& p, Time t) {
  if (!model_->floatingBase) {
    reportFault(&zmp_, ErrorCode::InvalidArgument, "needs a floating base (param floating_base)");
    return;
  }
  kinematics_(t);
  const Vector& v = velocity_(t);
  const Vector& a = acceleration_(t);
  if (!sizeFits(velocity_, v) || !sizeFits(acceleration_, a)) return;
  engine_->inverseDynamics(v, a, tau_);
  // The base's generalised force is the wrench the ground must supply: force and moment about
  // the base origin, in the base frame. The ZMP is where that wrench's moment has no horizontal
  // part on the plane z = 0.
  const Eigen::Isometry3d base = engine_->framePose(model_->frames.front());
  const Eigen::Vector3d f = base.linear() * tau_.head<3>();
  const Eigen::Vector3d n = base.linear() * tau_.segment<3>(3) + base.translation().cross(f);
  p.resize(3);
  if (f.z() <= 0) {
    p.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  p << -n.y() / f.z(), n.x() / f.z(), 0.0;
}

std::string Dynamic::displayModel() const {
  std::ostringstream s;
  s << model_->name << ": nq = nv = " << model_->nv << ", mass " << model_->totalMass << " kg\n";
  for (const Joint& j : model_->joints) {
    s << "  " << j.name << " (" << jointTypeName(j.type) << ") v[" << j.q << ".." << j.q + j.nq - 1
      << "] moves " << model_->bodies[j.body].name << "\n";
  }
  return s.str();
}

}  // namespace sot::dynamics
