// What a body is, as text: the JSON of `salto body --json` (schema "salto.body/1",
// docs/results.md) and the table `salto body` prints.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "salto/body.hpp"
#include "salto/body_summary.hpp"

namespace salto::io {

/// The JSON document: `schema`, `time` (s), `coordinates` (name -> rad at that time), `mass`
/// (kg), `com` (m, in B), `inertia` (3x3 rows, kg m^2, about the centre of mass, B axes),
/// `principal_moments` (kg m^2, ascending), `principal_axes` (the unit axis of each moment, in
/// B), `segments` (each `name`, `parent` (null for the root), `mass`, `com` in B,
/// `principal_moments`) and `notes` (what loading noticed). Numbers in shortest round-trip form.
std::string BodyJson(const BodyModel& model, const BodySummary& summary, double time,
                     const Eigen::VectorXd& q, const std::vector<std::string>& notes);

/// The readable form: a row per segment (name, parent, mass, centre of mass, principal moments)
/// and the whole body's mass, centre of mass, inertia and principal moments with their axes.
std::string BodyTable(const BodyModel& model, const BodySummary& summary, double time);

}  // namespace salto::io
