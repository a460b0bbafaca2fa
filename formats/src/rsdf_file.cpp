// Reads mc_rtc's RSDF surface files (format: formats/include/stance/formats/rsdf_file.hpp)
// with tinyxml2; every error names the file, the line and the element.
#include "stance/formats/rsdf_file.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "stance/kinematics/spatial.hpp"
#include "stance/planner/detail/polygon.hpp"

namespace stance::formats {
namespace {

using kinematics::Transform;
using kinematics::Vector3;
using Vector2 = Eigen::Vector2d;

[[noreturn]] void fail(const std::string& path, int line, const std::string& element, const std::string& expected) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + element + ": expected " + expected);
}

// Whitespace-separated finite numbers, exactly `count` of them.
std::vector<double> numbers(const char* text, int count, const std::string& path, int line,
                            const std::string& element) {
  std::vector<double> out;
  if (text != nullptr) {
    std::istringstream in(text);
    double value = 0.0;
    while (in >> value) out.push_back(value);
    if (!in.eof()) out.clear();  // something that is not a number
  }
  if (static_cast<int>(out.size()) != count ||
      !std::all_of(out.begin(), out.end(), [](double v) { return std::isfinite(v) && std::abs(v) <= 1e9; })) {
    fail(path, line, element, std::to_string(count) + " finite numbers");
  }
  return out;
}

Transform origin(const tinyxml2::XMLElement* surface, const std::string& path, const std::string& element) {
  Transform t;
  const tinyxml2::XMLElement* o = surface->FirstChildElement("origin");
  if (o == nullptr) return t;
  const std::string e = element + " <origin>";
  if (o->Attribute("xyz")) {
    const std::vector<double> xyz = numbers(o->Attribute("xyz"), 3, path, o->GetLineNum(), e + " xyz");
    t.translation = Vector3(xyz[0], xyz[1], xyz[2]);
  }
  if (o->Attribute("rpy")) {
    const std::vector<double> rpy = numbers(o->Attribute("rpy"), 3, path, o->GetLineNum(), e + " rpy");
    t.rotation = kinematics::rotationFromRpy(rpy[0], rpy[1], rpy[2]);
  }
  return t;
}

void readFile(planner::Robot& robot, const std::string& path) {
  tinyxml2::XMLDocument document;
  if (document.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    fail(path, document.ErrorLineNum(), "document", std::string("XML (") + document.ErrorStr() + ")");
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot") fail(path, 1, "document", "a <robot> element");
  kinematics::Model& model = robot.model;
  // Mirrors RSDF's inward +z to stance's outward one: a half turn about x.
  const Transform flip(kinematics::rotationFromRpy(3.141592653589793, 0.0, 0.0), Vector3::Zero());
  for (const tinyxml2::XMLElement* s = root->FirstChildElement("planar_surface"); s != nullptr;
       s = s->NextSiblingElement("planar_surface")) {
    const int line = s->GetLineNum();
    const char* name = s->Attribute("name");
    const char* link = s->Attribute("link");
    if (name == nullptr || *name == '\0') fail(path, line, "<planar_surface>", "a name");
    const std::string element = std::string("<planar_surface name=\"") + name + "\">";
    if (link == nullptr) fail(path, line, element, "a link");
    const kinematics::Index linkFrame = model.frameIndex(link);
    if (linkFrame == kinematics::kNoIndex) {
      fail(path, line, element + " link", std::string("a link of the URDF, not '") + link + "'");
    }
    if (model.frameIndex(name) != kinematics::kNoIndex || robot.surfaceIndex(name) >= 0) {
      fail(path, line, element, "a name no frame or surface of the robot has already");
    }
    std::vector<Vector2> polygon;
    const tinyxml2::XMLElement* points = s->FirstChildElement("points");
    if (points != nullptr) {
      for (const tinyxml2::XMLElement* p = points->FirstChildElement("point"); p != nullptr;
           p = p->NextSiblingElement("point")) {
        const std::vector<double> xy = numbers(p->Attribute("xy"), 2, path, p->GetLineNum(), element + " <point> xy");
        polygon.emplace_back(xy[0], -xy[1]);  // mirrored with the frame
      }
    }
    if (polygon.size() >= 3 && !planner::detail::isConvexCounterClockwise(polygon)) {
      std::reverse(polygon.begin(), polygon.end());
    }
    if (polygon.size() < 3 || !planner::detail::isConvexCounterClockwise(polygon)) {
      fail(path, line, element + " <points>", "a convex polygon of at least 3 points");
    }
    const kinematics::Frame& on = model.frames[linkFrame];
    model.frames.push_back({name, on.body, on.bodyFromFrame * origin(s, path, element) * flip});
    planner::RobotSurface surface;
    surface.name = name;
    surface.frame = static_cast<kinematics::Index>(model.frames.size() - 1);
    surface.polygon = std::move(polygon);
    surface.centre = planner::detail::polygonCentroid(surface.polygon);
    robot.surfaces.push_back(std::move(surface));
  }
}

}  // namespace

void addRsdfSurfaces(planner::Robot& robot, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(path, error)) {
    if (!fs::is_regular_file(path, error)) {
      throw std::runtime_error(path + ": expected an RSDF file or a directory of them");
    }
    readFile(robot, path);
    return;
  }
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(path)) {
    if (entry.path().extension() == ".rsdf") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(path + ": expected *.rsdf files in the directory, found none");
  for (const std::string& file : files) readFile(robot, file);
}

}  // namespace stance::formats
