#include "stance/physics/mujoco_model.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

#include <mujoco/mujoco.h>

namespace stance::physics {
namespace {

constexpr int kErrorLength = 1000;

// Compiles MJCF text through MuJoCo's virtual file system (no temporary file).
mjModel* compile(const std::string& xml) {
  const std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "stance_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(vfs.get());
    throw std::runtime_error("MuJoCo model: cannot hold the " + std::to_string(xml.size()) + "-byte MJCF in memory");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[kErrorLength] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, kErrorLength);
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo model: MuJoCo could not build it: ") + error);
  return model;
}

int idOf(const mjModel* model, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo model: no " + std::string(what) + " " + name + " after compiling");
  return id;
}

}  // namespace

MujocoModel::MujocoModel(const kinematics::Model& model, const collision::CollisionModel& robotShapes,
                         const std::vector<Obstacle>& obstacles, const std::vector<ContactPad>& pads,
                         const ModelSettings& settings)
    : kinematics_(&model), mjcf_(writeMjcf(model, robotShapes, obstacles, pads, settings)) {
  model_ = compile(mjcf_);
  const int bodies = model.bodyCount();
  mujocoBody_.resize(bodies);
  qposOfBody_.assign(bodies, -1);
  dofOfBody_.assign(bodies, -1);
  actuatorOfBody_.assign(bodies, -1);
  for (Index b = 0; b < bodies; ++b) {
    mujocoBody_[b] = idOf(model_, mjOBJ_BODY, model.bodyNames[b], "body");
    if (b == 0) continue;
    const int joint = idOf(model_, mjOBJ_JOINT, model.jointNames[b], "joint");
    qposOfBody_[b] = model_->jnt_qposadr[joint];
    dofOfBody_[b] = model_->jnt_dofadr[joint];
    actuatorOfBody_[b] = idOf(model_, mjOBJ_ACTUATOR, model.jointNames[b], "actuator");
  }
  robotBodyOfGeom_.assign(model_->ngeom, -1);
  obstacleOfGeom_.assign(model_->ngeom, -1);
  for (std::size_t s = 0; s < robotShapes.robotShapes().size(); ++s)
    robotBodyOfGeom_[idOf(model_, mjOBJ_GEOM, "robot_shape_" + std::to_string(s), "geom")] = robotShapes.robotShapes()[s].body;
  for (std::size_t p = 0; p < pads.size(); ++p)
    robotBodyOfGeom_[idOf(model_, mjOBJ_GEOM, "pad_" + std::to_string(p), "geom")] = pads[p].body;
  for (std::size_t o = 0; o < obstacles.size(); ++o)
    obstacleOfGeom_[idOf(model_, mjOBJ_GEOM, "obstacle_" + std::to_string(o), "geom")] = static_cast<int>(o);
  effort_.assign(bodies, 0.0);
  for (Index b = 1; b < bodies; ++b) effort_[b] = model_->actuator_ctrlrange[2 * actuatorOfBody_[b] + 1];
}

MujocoModel::~MujocoModel() { mj_deleteModel(model_); }

void MujocoModel::setConfiguration(mjData* data, const Eigen::VectorXd& q) const {
  const kinematics::Model& model = *kinematics_;
  if (q.size() != model.nq) throw std::invalid_argument("MuJoCo model: configuration of the wrong size");
  if (model.hasFreeFlyer()) {
    for (int i = 0; i < 3; ++i) data->qpos[i] = q[i];
    data->qpos[3] = q[6], data->qpos[4] = q[3], data->qpos[5] = q[4], data->qpos[6] = q[5];  // (w, x, y, z)
  }
  for (Index b = 1; b < model.bodyCount(); ++b) data->qpos[qposOfBody_[b]] = q[model.qIndex[b]];
  mju_zero(data->qvel, model_->nv);
  mju_zero(data->qacc_warmstart, model_->nv);
  mj_forward(model_, data);
}

Eigen::VectorXd MujocoModel::configuration(const mjData* data) const {
  const kinematics::Model& model = *kinematics_;
  Eigen::VectorXd q(model.nq);
  if (model.hasFreeFlyer()) {
    for (int i = 0; i < 3; ++i) q[i] = data->qpos[i];
    q[3] = data->qpos[4], q[4] = data->qpos[5], q[5] = data->qpos[6], q[6] = data->qpos[3];
  }
  for (Index b = 1; b < model.bodyCount(); ++b) q[model.qIndex[b]] = data->qpos[qposOfBody_[b]];
  return q;
}

double MujocoModel::jointPosition(const mjData* data, Index body) const { return data->qpos[qposOfBody_[body]]; }

double MujocoModel::jointVelocity(const mjData* data, Index body) const { return data->qvel[dofOfBody_[body]]; }

double& MujocoModel::control(mjData* data, Index body) const { return data->ctrl[actuatorOfBody_[body]]; }

}  // namespace stance::physics
