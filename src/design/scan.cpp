#include "salto/design/scan.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "salto/design/joint_ranges.hpp"

namespace salto::design {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// tau1 + tau5 this far below 0 (s) still counts as 0: the solves leave ~1e-12 s of noise.
constexpr double kZeroTime = 1e-12;

std::string Number(double x) { return std::isfinite(x) ? fmt::format("{}", x) : "nan"; }

}  // namespace

bool ScanOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (!(std::isfinite(somersaults) && somersaults > 0 && somersaults <= 20))
    return fail(fmt::format("somersaults must lie in (0, 20]; found {}", somersaults));
  if (max_twists < 0 || max_twists > 20)
    return fail(fmt::format("max twists must lie in 0..20; found {}", max_twists));
  if (!(std::isfinite(l_min) && l_min > 0))
    return fail(fmt::format("l-min must be positive; found {}", l_min));
  if (!(std::isfinite(l_max) && l_max >= l_min))
    return fail(fmt::format("l-max must be at least l-min ({}); found {}", l_min, l_max));
  if (!(std::isfinite(l_step) && l_step > 0))
    return fail(fmt::format("l-step must be positive; found {}", l_step));
  if ((l_max - l_min) / l_step > 10000)
    return fail(fmt::format("the l grid would have more than 10001 points ({} to {} by {})", l_min,
                            l_max, l_step));
  if (!(std::isfinite(flight_min) && flight_min > 0 && std::isfinite(flight_max) &&
        flight_max >= flight_min && flight_max <= 100))
    return fail(
        fmt::format("the flight-time range must satisfy 0 < min <= max <= 100 s; found [{}, {}]",
                    flight_min, flight_max));
  return design.IsValid(error);
}

namespace {

// What every point of one scan shares.
struct ScanContext {
  const BodyModel& body;
  const Technique& technique;
  const ScanOptions& options;
  KickEstimate kick;
};

bool Fatal(const DesignError& e) {
  return e.kind() == DesignError::Kind::kBadRequest || e.kind() == DesignError::Kind::kNotSteady;
}

// The twists of h half turns as text: "1 twist", "2.5 twists".
std::string TwistsText(int h) { return fmt::format("{:g} twist{}", h / 2.0, h == 2 ? "" : "s"); }

// An odd number of half twists with the mirrored stop: no timing returns L_B onto the axis
// (DesignDive refuses it with the nearest approach), so the core is not solved.
bool Unreturnable(const ScanContext& c, int h) { return h % 2 == 1 && !c.technique.HasOwnStop(); }

ScanRow ComputeRow(const ScanContext& c, int h, double l) {
  const double m = c.options.somersaults, I_yy = c.kick.somersault_inertia;
  ScanRow row;
  row.twists = h / 2;
  row.half_twists = h;
  row.l = l;
  if (h == 0) {
    row.flight_time = row.pure_somersault = kTwoPi * m * I_yy / l;
    row.feasible = true;
    return row;
  }
  row.flight_time = row.pure_somersault = row.tau3 = row.tau4 = kNaN;
  if (Unreturnable(c, h)) return row;
  try {
    const TwistCore core =
        SolveTwistCoreHalfTwists(c.body, c.technique, h, l, c.options.design, c.options.direction);
    row.tau3 = core.tau3;
    row.tau4 = core.tau4;
    row.pure_somersault = core.PureSomersaultTime(m, I_yy);
    row.flight_time = core.tau2 + core.tau3 + core.tau4 + row.pure_somersault;
    row.feasible = row.pure_somersault >= -kZeroTime;
  } catch (const DesignError& e) {
    if (Fatal(e)) throw;
    row.flight_time = row.pure_somersault = row.tau3 = row.tau4 = kNaN;
  }
  return row;
}

TwistLimit ComputeLimit(const ScanContext& c, int h) {
  const ScanOptions& o = c.options;
  const double m = o.somersaults, I_yy = c.kick.somersault_inertia;
  TwistLimit lim;
  lim.twists = h / 2;
  lim.half_twists = h;
  if (h == 0) {
    lim.reachable = true;
    lim.l_max = std::numeric_limits<double>::infinity();
    lim.min_flight_time = 0;
    lim.fits_range = true;
    lim.l_low = kTwoPi * m * I_yy / o.flight_max;
    lim.l_high = kTwoPi * m * I_yy / o.flight_min;
    return lim;
  }
  lim.min_somersaults = h / 2.0 * c.kick.rotation / kTwoPi;
  lim.l_max = lim.min_flight_time = lim.l_low = lim.l_high = kNaN;
  const Target at_max{m, h / 2, o.flight_max, h % 2 == 1, o.direction};
  try {
    if (Unreturnable(c, h)) {
      // the designer's refusal, with the nearest approach to the axis in numbers
      DesignDive(c.body, c.technique, at_max, o.design);
      throw DesignError(DesignError::Kind::kUnreachable, "no return onto the somersault axis");
    }
    const MinimumFlight mf =
        FindMinimumFlightHalfTwists(c.body, c.technique, m, h, o.design, o.direction);
    lim.reachable = true;
    lim.l_max = mf.l;
    lim.limit = mf.limit;
    lim.min_flight_time = mf.flight_time;
    lim.fits_range = mf.flight_time <= o.flight_max;
    if (lim.fits_range) {
      Target at_min = at_max;
      at_min.flight_time = o.flight_min;
      lim.l_low = DesignDive(c.body, c.technique, at_max, o.design).l;
      lim.l_high = mf.flight_time >= o.flight_min
                       ? mf.l
                       : DesignDive(c.body, c.technique, at_min, o.design).l;
    } else {
      lim.reason = fmt::format(
          "{} with {} somersaults need at least {:.3f} s of flight ({}), "
          "more than {} s",
          TwistsText(h), m, mf.flight_time, mf.Where(), o.flight_max);
    }
  } catch (const DesignError& e) {
    if (Fatal(e)) throw;
    lim.fits_range = false;
    lim.reason = e.what();
  }
  return lim;
}

}  // namespace

ScanResult Scan(const BodyModel& body, const Technique& technique, const ScanOptions& options,
                const ParallelOptions& parallel) {
  std::string why;
  if (!options.IsValid(&why)) throw DesignError(DesignError::Kind::kBadRequest, why);
  if (options.design.within_ranges)
    if (std::string outside = OutsideRangesOfMotion(technique); !outside.empty())
      throw DesignError(DesignError::Kind::kBadRequest,
                        "the technique leaves a joint range: " + outside);
  // the kick estimate checks the technique and the somersault shape, and carries I_yy
  const ScanContext context{body, technique, options, EstimateKick(body, technique)};
  std::vector<double> grid;
  for (int k = 0;; ++k) {
    const double l = options.l_min + k * options.l_step;
    if (l > options.l_max * (1 + 1e-12)) break;
    grid.push_back(l);
  }
  // the rows' twists in half turns: every whole twist, or every half twist
  const int step = options.half_twists ? 1 : 2;
  const std::size_t per_n = grid.size(), num_n = options.max_twists * (2 / step) + 1;
  ScanResult result;
  result.options = options;
  result.rows.resize(num_n * per_n);
  result.limits.resize(num_n);
  // one item per row, then one per limit; each writes only its own slot
  ParallelFor(num_n * per_n + num_n, parallel, [&](std::size_t i) {
    if (i < num_n * per_n) {
      result.rows[i] = ComputeRow(context, step * static_cast<int>(i / per_n), grid[i % per_n]);
    } else {
      const std::size_t n = i - num_n * per_n;
      result.limits[n] = ComputeLimit(context, step * static_cast<int>(n));
    }
  });
  for (const TwistLimit& lim : result.limits) {
    if (!lim.fits_range) continue;
    result.max_feasible_half_twists = lim.half_twists;
    if (lim.half_twists % 2 == 0) result.max_feasible_twists = lim.twists;
  }
  return result;
}

std::string ScanCsv(const ScanResult& result) {
  std::string out = "twists,l,flight_time,pure_somersault,tau3,tau4,feasible\n";
  for (const ScanRow& r : result.rows)
    out += fmt::format("{:g},{},{},{},{},{},{}\n", r.half_twists / 2.0, Number(r.l),
                       Number(r.flight_time), Number(r.pure_somersault), Number(r.tau3),
                       Number(r.tau4), r.feasible ? 1 : 0);
  return out;
}

}  // namespace salto::design
