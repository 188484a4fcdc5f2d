// Flight time against angular momentum for m somersaults and n = 0..N twists: the data of
// Dullin & Tong's figure "flight time against angular momentum for m = 1.5, n = 0..4,
// tau2 = tau4 = 1/4", from the simulator (each point is a designed dive's timing), and the
// largest number of twists that fits a range of flight times.
#pragma once

#include <string>
#include <vector>

#include "salto/body.hpp"
#include "salto/design/designer.hpp"
#include "salto/parallel.hpp"

namespace salto::design {

/// What to scan. The l grid is l_min, l_min + l_step, ... up to l_max (included within
/// rounding). The technique's somersault shape (straight, piked, tucked: HumanTechniqueIn) is
/// the one every point turns in between the twists.
struct ScanOptions {
  double somersaults = 1.5;  ///< m
  int max_twists = 4;        ///< N: rows for n = 0..N
  /// Rows every half twist, n = 0, 1/2, 1, ..., N, instead of every whole twist. An odd number
  /// of half twists needs a technique with its own stop action (Technique::stop); with the
  /// mirrored stop its rows are infeasible and its limit says by how much the return misses the
  /// axis (docs/design.md, "Dive codes").
  bool half_twists = false;
  /// Forward (L_B(0) = (0, l, 0)) or backward ((0, -l, 0)) somersaults.
  SomersaultDirection direction = SomersaultDirection::kForward;
  double l_min = 40;   ///< kg m^2/s, the first momentum of the grid (> 0)
  double l_max = 160;  ///< kg m^2/s, the last momentum of the grid (>= l_min)
  double l_step = 5;   ///< kg m^2/s, the grid spacing (> 0)
  /// s, the shortest flight of the range for which the largest feasible n is reported (the
  /// paper: a typical dive has 1.5 < T_air < 2.0 s).
  double flight_min = 1.5;
  double flight_max = 2.0;  ///< s, the longest flight of that range (>= flight_min, <= 100)
  DesignOptions design;     ///< the designer's options, the same at every point

  /// True when the options are in range; otherwise false with a reason in *error.
  bool IsValid(std::string* error) const;
};

/// One point of the figure: at momentum l, the flight time that gives m somersaults with n
/// twists. feasible is false where tau1 + tau5 would be negative (the core already makes more
/// than m somersaults) or the core has no solution at this l (n twists do not fit); the times
/// are then still reported where they are defined (NaN otherwise).
struct ScanRow {
  int twists = 0;              ///< whole twists: half_twists / 2 rounded down
  int half_twists = 0;         ///< n in half turns (2 n)
  double l = 0;                ///< kg m^2/s
  double flight_time = 0;      ///< T_air, s
  double pure_somersault = 0;  ///< tau1 + tau5, s
  double tau3 = 0;             ///< s, stage 3 (twisting) of the core (0 for n = 0)
  double tau4 = 0;             ///< s, stage 4 (the move back) of the core (0 for n = 0)
  bool feasible = false;       ///< the core was solved and tau1 + tau5 >= 0 (always for n = 0)
};

/// Per n: where the curve ends (tau1 + tau5 = 0) and which momenta fit the flight range.
struct TwistLimit {
  int twists = 0;              ///< whole twists: half_twists / 2 rounded down
  int half_twists = 0;         ///< n in half turns (2 n)
  bool reachable = false;      ///< some l gives m somersaults with n twists
  double min_somersaults = 0;  ///< turns, the kick-model lower bound (n >= 1; 0 for n = 0)
  double l_max = 0;            ///< kg m^2/s, momentum of the shortest flight (NaN if none)
  /// what ends the curve at l_max (n >= 1 and reachable)
  MinimumFlight::Limit limit = MinimumFlight::Limit::kPureTwisting;
  double min_flight_time = 0;  ///< s, that shortest flight (NaN if not reachable)
  bool fits_range = false;     ///< min_flight_time <= flight_max
  double l_low = 0;            ///< kg m^2/s, momentum for flight_max (NaN unless fits_range)
  double l_high = 0;           ///< kg m^2/s, momentum for max(flight_min, min_flight_time), or NaN
  std::string reason;          ///< why not reachable or not fitting, in numbers
};

/// What Scan gives: the figure's points and, per n, the limits and the fit to the flight range.
struct ScanResult {
  ScanOptions options;             ///< the options scanned with
  std::vector<ScanRow> rows;       ///< n-major, then increasing l
  std::vector<TwistLimit> limits;  ///< n = 0..N (every half twist with half_twists)
  int max_feasible_twists = -1;    ///< largest whole n that fits [flight_min, flight_max]; -1: none
  /// largest n in half turns (2 n) that fits [flight_min, flight_max], among the rows scanned
  /// (odd ones only with ScanOptions::half_twists); -1: none
  int max_feasible_half_twists = -1;
};

/// Scans the technique on the body. Throws DesignError kBadRequest for bad options or a
/// technique that does not fit; other failures at single points become infeasible rows.
/// The points (one per row, one limit per n) are independent and run on parallel.threads
/// threads; the result is the same bit for bit for every thread count. parallel.progress counts
/// points: rows.size() + limits.size() of them.
ScanResult Scan(const BodyModel& body, const Technique& technique, const ScanOptions& options,
                const ParallelOptions& parallel = {});

/// The rows as CSV with the header "twists,l,flight_time,pure_somersault,tau3,tau4,feasible"
/// (twists in turns, 1.5 for a row of three half twists; shortest round-trip numbers, nan
/// where undefined, feasible as 0/1).
std::string ScanCsv(const ScanResult& result);

}  // namespace salto::design
