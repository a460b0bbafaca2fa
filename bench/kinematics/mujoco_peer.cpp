#include "mujoco_peer.hpp"

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace stance::bench {
namespace {

constexpr int kErrorLength = 1000;

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Inserts `addition` right after the first occurrence of `marker` in `xml`.
void insertAfter(std::string& xml, const std::string& marker, const std::string& addition,
                 const std::string& what) {
  const std::size_t at = xml.find(marker);
  if (at == std::string::npos) throw std::runtime_error("MuJoCo MJCF: cannot find " + what);
  xml.insert(at + marker.size(), addition);
}

// The URDF model, compiled by MuJoCo with its root welded to the world, saved as MJCF.
std::string urdfAsMjcf(mjModel* urdfModel, const std::string& urdfPath) {
  char error[kErrorLength] = "";
  const std::filesystem::path saved = std::filesystem::temp_directory_path() /
                                      ("stance_bench_mujoco_" + std::to_string(getpid()) + ".xml");
  if (!mj_saveLastXML(saved.c_str(), urdfModel, error, kErrorLength))
    throw std::runtime_error(urdfPath + ": MuJoCo could not save it as MJCF: " + error);
  std::string xml = readFile(saved);
  std::filesystem::remove(saved);
  return xml;
}

mjModel* loadFromString(const std::string& xml, const std::string& sourceName) {
  const std::unique_ptr<mjVFS> vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "stance_bench_free_flyer.xml";
  mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size()));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[kErrorLength] = "";
  mjModel* model = mj_loadXML(name, vfs.get(), error, kErrorLength);
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(sourceName + " (as MJCF with a free joint): MuJoCo: " + error);
  return model;
}

}  // namespace

MujocoPeer::MujocoPeer(const BenchSetup& setup) {
  const kinematics::Model& stance = setup.model;
  char error[kErrorLength] = "";
  mjModel* urdfModel = mj_loadXML(setup.urdfPath.c_str(), nullptr, error, kErrorLength);
  if (!urdfModel) throw std::runtime_error(setup.urdfPath + ": MuJoCo: " + error);

  // Offset of the foot frame in the nearest body that keeps its identity after fusing
  // (one with a joint, or the root), composed up the chain of fixed links at full precision.
  int body = mj_name2id(urdfModel, mjOBJ_BODY, kFootFrame);
  if (body < 0) throw std::runtime_error(setup.urdfPath + ": MuJoCo has no body " + kFootFrame);
  while (urdfModel->body_jntnum[body] == 0 && urdfModel->body_parentid[body] != 0) {
    mjtNum inParent[3];
    mju_rotVecQuat(inParent, footOffset_, urdfModel->body_quat + 4 * body);
    mju_add3(footOffset_, inParent, urdfModel->body_pos + 3 * body);
    body = urdfModel->body_parentid[body];
  }
  const std::string footParent = mj_id2name(urdfModel, mjOBJ_BODY, body);

  std::string xml = urdfAsMjcf(urdfModel, setup.urdfPath);
  mj_deleteModel(urdfModel);
  const std::string root = stance.bodyNames[0];
  insertAfter(xml, "<compiler", " fusestatic=\"true\"", "<compiler>");
  insertAfter(xml, "<body name=\"" + root + "\" pos=\"0 0 0\">", "\n<freejoint name=\"root\"/>",
              "the root body " + root);
  model_ = loadFromString(xml, setup.urdfPath);
  data_ = mj_makeData(model_);
  if (model_->nv != stance.nv || model_->nq != stance.nq)
    throw std::runtime_error(setup.urdfPath + ": MuJoCo's nq/nv differ from stance's");
  footBody_ = mj_name2id(model_, mjOBJ_BODY, footParent.c_str());

  // Configurations in MuJoCo's layout: [position, quaternion (w, x, y, z), joints by name].
  for (const Eigen::VectorXd& q : setup.configurations) {
    std::vector<mjtNum> qpos(model_->nq);
    qpos[0] = q[0], qpos[1] = q[1], qpos[2] = q[2];
    qpos[3] = q[6], qpos[4] = q[3], qpos[5] = q[4], qpos[6] = q[5];
    for (kinematics::Index b = 1; b < stance.bodyCount(); ++b) {
      const int joint = mj_name2id(model_, mjOBJ_JOINT, stance.jointNames[b].c_str());
      if (joint < 0) throw std::runtime_error("MuJoCo model lacks joint " + stance.jointNames[b]);
      qpos[model_->jnt_qposadr[joint]] = q[stance.qIndex[b]];
    }
    qpos_.push_back(std::move(qpos));
  }
}

MujocoPeer::~MujocoPeer() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void MujocoPeer::setConfiguration(int k) { mju_copy(data_->qpos, qpos_[k].data(), model_->nq); }

int MujocoPeer::dofOf(const std::string& jointName) const {
  const int joint = mj_name2id(model_, mjOBJ_JOINT, jointName.c_str());
  return joint < 0 ? -1 : model_->jnt_dofadr[joint];
}

void MujocoPeer::footPosition(mjtNum out[3]) const {
  mju_rotVecMat(out, footOffset_, data_->xmat + 9 * footBody_);
  mju_addTo3(out, data_->xpos + 3 * footBody_);
}

}  // namespace stance::bench
