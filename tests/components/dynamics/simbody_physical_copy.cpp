#include "simbody_physical_copy.hpp"

#include <Eigen/Eigenvalues>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace sot::dynamics::robots {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// The <inertia .../> element with the triangle inequality restored, or "" when it holds.
std::string physicalInertia(const std::string& element) {
  static const std::regex attribute(R"re((i[xyz]{2})\s*=\s*"([^"]*)")re");
  std::map<std::string, double> a;
  for (auto it = std::sregex_iterator(element.begin(), element.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    a[(*it)[1].str()] = std::stod((*it)[2].str());
  }
  Eigen::Matrix3d i;
  i << a["ixx"], a["ixy"], a["ixz"], a["ixy"], a["iyy"], a["iyz"], a["ixz"], a["iyz"], a["izz"];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(i);
  Eigen::Vector3d m = eigen.eigenvalues();  // ascending
  const double excess = m(2) - m(0) - m(1);
  if (excess <= 0) return "";
  m(0) += 0.5 * excess;
  m(1) += 0.5 * excess;
  const Eigen::Matrix3d r = eigen.eigenvectors();
  const Eigen::Matrix3d p = r * m.asDiagonal() * r.transpose();
  return "<inertia ixx=\"" + num(p(0, 0)) + "\" ixy=\"" + num(p(0, 1)) + "\" ixz=\"" +
         num(p(0, 2)) + "\" iyy=\"" + num(p(1, 1)) + "\" iyz=\"" + num(p(1, 2)) + "\" izz=\"" +
         num(p(2, 2)) + "\"/>";
}

}  // namespace

PhysicalCopy physicalCopy(const std::string& urdfPath, const std::string& directory,
                          const std::string& tag) {
  std::ifstream in(urdfPath, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string xml = buffer.str();
  static const std::regex element(R"re(<link\s+name\s*=\s*"([^"]*)"|<inertia\b[^>]*/>)re");
  PhysicalCopy out{urdfPath, {}};
  std::string copy;
  std::string link;
  std::size_t done = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element);
       it != std::sregex_iterator(); ++it) {
    if ((*it)[1].matched) {
      link = (*it)[1].str();
      continue;
    }
    const std::string fixed = physicalInertia(it->str());
    if (fixed.empty()) continue;
    const auto at = static_cast<std::size_t>(it->position(0));
    copy += xml.substr(done, at - done) + fixed;
    done = at + static_cast<std::size_t>(it->length(0));
    out.links.push_back(link);
  }
  if (out.links.empty()) return out;
  copy += xml.substr(done);
  out.path = (std::filesystem::path(directory) / (tag + ".urdf")).string();
  std::ofstream(out.path, std::ios::binary) << copy;
  return out;
}

}  // namespace sot::dynamics::robots
