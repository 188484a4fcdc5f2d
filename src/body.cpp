#include "salto/body.hpp"

#include "salto/mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unordered_map>

namespace salto {
namespace {

// Slack for the triangle inequality of principal moments, relative to the trace: a thin rod
// or a flat plate sits exactly on the boundary and must pass despite rounding in the file.
constexpr double kTriangleSlack = 1e-9;
// Slack for symmetry and orthonormality checks, relative to the matrix norm.
constexpr double kMatrixSlack = 1e-9;

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

bool Finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

void CheckInertia(int k, const Eigen::Matrix3d& I) {
  if (!Finite(I)) throw ModelError(k, "inertia", "inertia has a non-finite component");
  const double scale = I.norm();
  if ((I - I.transpose()).norm() > kMatrixSlack * scale)
    throw ModelError(k, "inertia", "inertia tensor is not symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d l = eig.eigenvalues();  // ascending
  // a point mass (all moments 0) is a segment too: .bioMod models have them
  if (!(l(0) >= -kTriangleSlack * l.sum()))
    throw ModelError(k, "inertia",
                     "inertia is not positive semi-definite (smallest principal moment " +
                         Num(l(0)) + " kg m^2); every principal moment must be >= 0");
  if (l(0) + l(1) < l(2) * (1 - kTriangleSlack) - kTriangleSlack * l.sum())
    throw ModelError(k, "inertia",
                     "principal moments " + Num(l(0)) + ", " + Num(l(1)) + ", " + Num(l(2)) +
                         " kg m^2 break the triangle inequality (" + Num(l(0)) + " + " + Num(l(1)) +
                         " < " + Num(l(2)) + "): no rigid body has them");
}

void CheckRotation(int k, const Eigen::Matrix3d& R) {
  if (!Finite(R) || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > kMatrixSlack ||
      R.determinant() < 0)
    throw ModelError(k, "joint.rotation", "joint offset is not a proper rotation");
}

}  // namespace

BodyModel BodyModel::Build(const std::vector<SegmentSpec>& specs) {
  if (specs.empty()) throw ModelError(-1, "segments", "a body needs at least one segment");
  const int n = static_cast<int>(specs.size());

  // names, parents and the tree
  std::unordered_map<std::string, int> by_name;
  for (int k = 0; k < n; ++k) {
    const auto& s = specs[k];
    if (s.name.empty()) throw ModelError(k, "name", "segment name is empty");
    if (!by_name.emplace(s.name, k).second)
      throw ModelError(k, "name", "segment name '" + s.name + "' is used twice");
  }
  std::vector<int> parent_spec(n, -1);
  if (!specs[0].parent.empty())
    throw ModelError(0, "parent", "the first segment is the root and has no parent");
  for (int k = 1; k < n; ++k) {
    const auto& s = specs[k];
    if (s.parent.empty())
      throw ModelError(k, "parent",
                       "segment '" + s.name + "' has no parent; only the first segment is a root");
    auto it = by_name.find(s.parent);
    if (it == by_name.end())
      throw ModelError(
          k, "parent",
          "parent '" + s.parent + "' of segment '" + s.name + "' is not a segment of this body");
    if (it->second == k)
      throw ModelError(k, "parent", "segment '" + s.name + "' is its own parent");
    parent_spec[k] = it->second;
  }
  // parents-first order (breadth-first from the root); a segment not reached lies on a cycle
  std::vector<std::vector<int>> children(n);
  for (int k = 1; k < n; ++k) children[parent_spec[k]].push_back(k);
  std::vector<int> order{0};
  for (size_t i = 0; i < order.size(); ++i)
    for (int c : children[order[i]]) order.push_back(c);
  if (static_cast<int>(order.size()) != n) {
    std::vector<bool> reached(n, false);
    for (int k : order) reached[k] = true;
    for (int k = 0; k < n; ++k)
      if (!reached[k])
        throw ModelError(
            k, "parent",
            "segment '" + specs[k].name + "' lies on a cycle of parents, not on a tree");
  }
  std::vector<int> model_index(n);
  for (int i = 0; i < n; ++i) model_index[order[i]] = i;

  BodyModel model;
  std::unordered_map<std::string, int> coordinate_names;
  for (int i = 0; i < n; ++i) {
    const int k = order[i];
    const auto& s = specs[k];
    if (!std::isfinite(s.mass) || !(s.mass > 0))
      throw ModelError(
          k, "mass",
          "mass of '" + s.name + "' is " + Num(s.mass) + " kg; it must be a positive number");
    if (!Finite(s.p_SoScm_S)) throw ModelError(k, "com", "centre of mass is not finite");
    if (!Finite(s.p_PoSo_P)) throw ModelError(k, "joint.origin", "joint origin is not finite");
    CheckInertia(k, s.I_Scm_S);
    CheckRotation(k, s.R_PJ0);
    if (s.coordinates.size() > 3)
      throw ModelError(
          k, "joint.coordinates",
          "a joint has 0 to 3 coordinates, found " + std::to_string(s.coordinates.size()));
    if (i == 0 && !s.coordinates.empty())
      throw ModelError(k, "joint.coordinates",
                       "the root segment has no joint; its motion is the free flight");

    Segment seg;
    seg.name = s.name;
    seg.parent = i == 0 ? -1 : model_index[parent_spec[k]];
    seg.mass = s.mass;
    seg.p_SoScm_S = s.p_SoScm_S;
    seg.I_Scm_S = 0.5 * (s.I_Scm_S + s.I_Scm_S.transpose());
    seg.p_PoSo_P = s.p_PoSo_P;
    seg.R_PJ0 = s.R_PJ0;
    seg.first_coordinate = model.num_coordinates();
    seg.spec_index = k;
    for (size_t j = 0; j < s.coordinates.size(); ++j) {
      const auto& c = s.coordinates[j];
      const std::string field = "joint.coordinates[" + std::to_string(j) + "]";
      if (c.name.empty()) throw ModelError(k, field + ".name", "coordinate name is empty");
      if (!coordinate_names.emplace(c.name, model.num_coordinates()).second)
        throw ModelError(k, field + ".name", "coordinate name '" + c.name + "' is used twice");
      const double norm = c.axis.norm();
      if (!std::isfinite(norm) || !(norm > 1e-12))
        throw ModelError(k, field + ".axis",
                         "axis of coordinate '" + c.name + "' must be a finite non-zero vector");
      seg.axes.push_back(c.axis / norm);
      model.coordinates_.push_back({c.name, i, static_cast<int>(j)});
    }
    model.total_mass_ += s.mass;
    model.segments_.push_back(std::move(seg));
  }
  // point-mass segments on one line (or one point) leave the body without inertia about an axis
  Workspace ws(model);
  ws.q.setZero();
  ws.qdot.setZero();
  const Eigen::Vector3d J =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(
          ComputeMassProperties(model, ws.q.data(), ws.qdot.data(), &ws).I_Cm_B,
          Eigen::EigenvaluesOnly)
          .eigenvalues();
  if (!(J(0) > kTriangleSlack * J.sum()))
    throw ModelError(-1, "inertia",
                     "the whole body has no moment of inertia about some axis through its centre "
                     "of mass (principal moments " + Num(J(0)) + ", " + Num(J(1)) + ", " +
                         Num(J(2)) + " kg m^2): give its segments inertia");
  return model;
}

int BodyModel::FindSegment(const std::string& name) const {
  for (int i = 0; i < num_segments(); ++i)
    if (segments_[i].name == name) return i;
  return -1;
}

int BodyModel::FindCoordinate(const std::string& name) const {
  for (int i = 0; i < num_coordinates(); ++i)
    if (coordinates_[i].name == name) return i;
  return -1;
}

std::vector<SegmentSpec> BodyModel::ToSpecs() const {
  std::vector<SegmentSpec> specs;
  for (const auto& seg : segments_) {
    SegmentSpec s;
    s.name = seg.name;
    s.parent = seg.parent < 0 ? "" : segments_[seg.parent].name;
    s.mass = seg.mass;
    s.p_SoScm_S = seg.p_SoScm_S;
    s.I_Scm_S = seg.I_Scm_S;
    s.p_PoSo_P = seg.p_PoSo_P;
    s.R_PJ0 = seg.R_PJ0;
    for (size_t j = 0; j < seg.axes.size(); ++j)
      s.coordinates.push_back({coordinates_[seg.first_coordinate + j].name, seg.axes[j]});
    specs.push_back(std::move(s));
  }
  return specs;
}

}  // namespace salto
