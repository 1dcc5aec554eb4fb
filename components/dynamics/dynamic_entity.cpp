#include "dynamic_entity.hpp"

#include <sot/error.hpp>
#include <sstream>

namespace sot::dynamics {

struct Dynamic::OpPoint {
  OpPoint(Dynamic& owner, const std::string& name, const Frame& f)
      : frame(f),
        pose(&owner, name,
             [this, &owner](Homogeneous& m, Time t) {
               owner.kinematics_(t);
               m = framePose(owner.data_->kin, frame).matrix();
             },
             {&owner.kinematics_}),
        jacobian(&owner, "J" + name,
                 [this, &owner](Matrix& j, Time t) {
                   owner.kinematics_(t);
                   j.resize(6, owner.model_->nv);
                   frameJacobian(*owner.model_, owner.data_->kin, frame, j);
                 },
                 {&owner.kinematics_}) {}
  Frame frame;
  Output<Homogeneous> pose;
  Output<Matrix> jacobian;
};

Dynamic::Dynamic(const std::string& name)
    : Entity(name),
      com_(this, "com",
           [this](Vector& c, Time t) {
             kinematics_(t);
             c = centerOfMass(*model_, data_->kin);
           },
           {&kinematics_}),
      jcom_(this, "Jcom",
            [this](Matrix& j, Time t) {
              kinematics_(t);
              j.resize(3, model_->nv);
              comJacobian(*model_, data_->kin, j);
            },
            {&kinematics_}),
      inertia_(this, "inertia",
               [this](Matrix& m, Time t) {
                 kinematics_(t);
                 m.resize(model_->nv, model_->nv);
                 crba(*model_, *data_, m);
               },
               {&kinematics_}),
      dynamicDrift_(this, "dynamicDrift",
                    [this](Vector& b, Time t) {
                      kinematics_(t);
                      const Vector& v = velocity_(t);
                      checkSize(v, "velocity");
                      b.resize(model_->nv);
                      rnea(*model_, *data_, v, zero_, b);
                    },
                    {&kinematics_, &velocity_}),
      gravityTorque_(this, "gravityTorque",
                     [this](Vector& g, Time t) {
                       kinematics_(t);
                       g.resize(model_->nv);
                       rnea(*model_, *data_, zero_, zero_, g);
                     },
                     {&kinematics_}) {
  addCommand("createOpPoint", "Create op-point NAME on URDF link or joint FRAME",
             [this](const std::string& n, const std::string& f) { createOpPoint(n, f); });
  addCommand("getJointNames", "Joint names in the order of q", [this] {
    ValueList names;
    for (const auto& n : model_->jointNames()) names.emplace_back(n);
    return names;
  });
  addCommand("getDimension", "Size of q and v (nv)",
             [this] { return static_cast<std::int64_t>(model_->nv); });
  addCommand("displayModel", "Bodies, joints and frames of the model",
             [this] { return displayModel(); });
}

Dynamic::~Dynamic() = default;

ParamSchema Dynamic::paramSchema() {
  ParamSchema s;
  s.add("urdf", ParamType::Path, "The robot's URDF file").mandatory();
  s.add("floating_base", ParamType::Bool, "Prepend a free flyer (x, y, z, roll, pitch, yaw)")
      .byDefault(false);
  s.add("op_points", ParamType::StringMap, "Op-points: NAME -> URDF link or joint");
  return s;
}

void Dynamic::configure(const Params& params) {
  ModelOptions o;
  o.floatingBase = params.getBool("floating_base");
  model_ = std::make_unique<RobotModel>(loadUrdfFile(params.getString("urdf"), o));
  data_ = std::make_unique<DynamicsData>(*model_);
  zero_ = Vector::Zero(model_->nv);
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

void Dynamic::checkSize(const Vector& v, const char* what) const {
  if (v.size() != model_->nv) {
    throw Error(ErrorCode::InvalidArgument, std::string(what) + " has size " +
                                                std::to_string(v.size()) + ", expected " +
                                                std::to_string(model_->nv));
  }
}

void Dynamic::kinematics(std::int64_t& stamp, Time t) {
  const Vector& q = position_(t);
  checkSize(q, "position");
  updateTransforms(*model_, *data_, q);
  ++stamp;
}

std::string Dynamic::displayModel() const {
  std::ostringstream s;
  s << model_->name << ": nq = nv = " << model_->nv << ", mass " << model_->totalMass << " kg\n";
  for (const Joint& j : model_->joints) {
    s << "  " << j.name << " (" << jointTypeName(j.type) << ") v[" << j.q << ".." << j.q + j.nq - 1
      << "] moves " << model_->bodies[static_cast<std::size_t>(j.body)].name << "\n";
  }
  return s.str();
}

}  // namespace sot::dynamics
