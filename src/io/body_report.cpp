#include "salto/io/body_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace salto::io {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::string BodyJson(const BodyModel& model, const BodySummary& s, double time,
                     const Eigen::VectorXd& q, const std::vector<std::string>& notes) {
  using nlohmann::json;
  json doc;
  doc["schema"] = "salto.body/1";
  doc["time"] = time;
  doc["frame"] = "B";
  json coordinates = json::object();
  for (int i = 0; i < model.num_coordinates(); ++i) coordinates[model.coordinate(i).name] = q[i];
  doc["coordinates"] = coordinates;
  doc["mass"] = s.mass;
  doc["com"] = Vec(s.p_BoCm_B);
  json inertia = json::array();
  for (int r = 0; r < 3; ++r) inertia.push_back(Vec(s.I_Cm_B.row(r).transpose()));
  doc["inertia"] = inertia;
  doc["principal_moments"] = Vec(s.principal.moments);
  json axes = json::array();
  for (int k = 0; k < 3; ++k) axes.push_back(Vec(s.principal.axes.col(k)));
  doc["principal_axes"] = axes;
  json segments = json::array();
  for (const SegmentSummary& g : s.segments)
    segments.push_back({{"name", g.name},
                        {"parent", g.parent.empty() ? json(nullptr) : json(g.parent)},
                        {"mass", g.mass},
                        {"com", Vec(g.p_BoScm_B)},
                        {"principal_moments", Vec(g.principal.moments)}});
  doc["segments"] = segments;
  doc["notes"] = notes;
  return doc.dump(2) + "\n";
}

std::string BodyTable(const BodyModel& model, const BodySummary& s, double time) {
  size_t width = 7;  // "segment"
  for (const SegmentSummary& g : s.segments)
    width = std::max({width, g.name.size(), g.parent.size()});
  std::string out = fmt::format(
      "Body: {} segments, {} coordinates, at t = {} s (B: the root segment's frame, x forward, "
      "y left, z up)\n",
      model.num_segments(), model.num_coordinates(), time);
  out += fmt::format("  {:<{}}  {:<{}}  {:>9}  {:>26}  {:>32}\n", "segment", width, "parent", width,
                     "mass kg", "centre of mass in B, m", "principal moments, kg m^2");
  for (const SegmentSummary& g : s.segments)
    out += fmt::format(
        "  {:<{}}  {:<{}}  {:>9.4f}  {:>8.4f} {:>8.4f} {:>8.4f}  {:>10.5f} "
        "{:>10.5f} {:>10.5f}\n",
        g.name, width, g.parent.empty() ? "-" : g.parent, width, g.mass, g.p_BoScm_B.x(),
        g.p_BoScm_B.y(), g.p_BoScm_B.z(), g.principal.moments[0], g.principal.moments[1],
        g.principal.moments[2]);
  out += fmt::format("Whole body\n  mass               {:.6g} kg\n", s.mass);
  out += fmt::format("  centre of mass     ({:.6f}, {:.6f}, {:.6f}) m in B\n", s.p_BoCm_B.x(),
                     s.p_BoCm_B.y(), s.p_BoCm_B.z());
  out += "  inertia about it   kg m^2, B axes\n";
  for (int r = 0; r < 3; ++r)
    out += fmt::format("                     {:>10.6f} {:>10.6f} {:>10.6f}\n", s.I_Cm_B(r, 0),
                       s.I_Cm_B(r, 1), s.I_Cm_B(r, 2));
  out += "  principal moments  kg m^2, with their axes in B\n";
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = s.principal.axes.col(k);
    out += fmt::format("                     {:>10.6f}  along ({:.4f}, {:.4f}, {:.4f})\n",
                       s.principal.moments[k], a.x(), a.y(), a.z());
  }
  return out;
}

}  // namespace salto::io
