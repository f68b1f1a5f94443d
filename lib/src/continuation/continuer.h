// Private to the continuation (not installed): the state of one continuation, class
// Continuer, and the helpers that the drivers of branches share.
//
// A Continuer follows a branch on its own clone of the return map, in the unknowns
// y = (z, q), q = p / sigma, of gaitcont/continuation/branch.h. Its members are defined by
// concept:
//   continuer.cc        the map along the branch: P and DP at a point, dF/dq by central
//                       differences, the tangent, the test functions, the first gait, figures
//   corrector.cc        the predictor and the Newton corrector on the bordered system
//   step_control.cc     one direction of a branch (a leg): steps, their lengths, its ends
//   event_location.cc   events between accepted points (Illinois method) and the boundary
//                       beyond which the step fails (bisection)
// The drivers: branch.cc (ContinueBranch), branch_switching.cc (ContinuePeriodDoubled),
// run_branches.cc (RunBranches, FamilyJobs); continuation_options.cc checks the options.
#pragma once

#include <chrono>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaitcont/continuation/bifurcation.h"
#include "gaitcont/continuation/branch.h"
#include "gaitcont/continuation/grazing.h"
#include "gaitcont/internal/eigen.h"
#include "gaitcont/poincare/return_map.h"

namespace gaitcont::internal {

using Clock = std::chrono::steady_clock;
constexpr int kMaxBordered = kMaxSectionDim + 1;
using BVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBordered, 1>;
using BMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBordered, kMaxBordered>;

// Test functions, in this order, at every point.
constexpr int kTestFold = 0, kTestPeriodDoubling = 1, kTestNeimarkSacker = 2, kTests = 3;
// A leg near a grazing whose step length falls below this fraction of the distance to the
// extrapolated grazing ends there (Continuer::EndGrazing).
constexpr double kGrazingStall = 1e-3;
constexpr BranchEventType kTestTypes[kTests] = {
    BranchEventType::kFold, BranchEventType::kPeriodDoubling, BranchEventType::kNeimarkSacker};

// A point y = (z, q), q = p / sigma, with what the corrector and the tests need there.
struct Point {
  BVec y;
  double p = 0.0;
  StepRecord record;  // of P (with DP when has_dp)
  bool has_dp = false;
  SectionMatrix DP;
  double input_work = 0.0;  // from the central differences in p (see Figures)
  SectionVector F;          // P(z) - z
  SectionVector Fq;         // dF/dq = sigma dP/dp
  double residual = 0.0;
  BVec tangent;
  std::vector<Multiplier> multipliers;
  double tests[kTests] = {0, 0, 0};
  int iterations = 0;
  double arclength = 0.0;
};

// Why a correction failed.
struct Failure {
  enum Kind { kNone, kStep, kCorrector, kRange } kind = kNone;
  StepOutcome outcome = StepOutcome::kHeelStrike;
  std::string message;
  // When the failing step failed (its record's duration): for kStep, and for a kCorrector
  // that a failing step caused ("left the viable region"); 0 for any other failure.
  double time = 0.0;
  bool physical() const { return kind == kStep && IsPhysicalFailure(outcome); }
};

// One direction of a branch: its points after the start, events and how it ended.
struct Leg {
  std::vector<Point> points;  // the start excluded
  struct Event {
    BranchEvent event;
    int position = 0;  // lies between leg point position-1 and position (0: the start)
  };
  std::vector<Event> events;
  BranchTermination termination = BranchTermination::kNotRun;
  std::string message;
};

// The unit vector of q in y = (z, q): the constraint of a fixed parameter, and the
// orientation of a start's tangent (toward increasing p).
BVec ParameterAxis(int n);

// Unit null vector of [DP - I, Fq] at pt, oriented along `orient`.
BVec Tangent(const Point& pt, const BVec& orient, int n);

// One continuation in options.parameter on a clone of `map`. Its evaluations and rejected
// steps are counted in *summary; the rest of the summary is the drivers'.
class Continuer {
 public:
  Continuer(const ReturnMap& map, const ContinuationOptions& o, BranchSummary* summary);

  // Dimension of z.
  int n() const { return n_; }

  // The first gait, solved at p0 by the start solver (summary->start_solve says how), with
  // its tangent toward increasing p and analysed.
  bool Start(double p0, Point* start);
  // The gait z at p taken as the start of a branch, not corrected: P, DP and dF/dq there.
  // The start's parameter comes back exactly from its q.
  bool StartAt(const SectionVector& z, double p, Point* pt, Failure* f);

  // Newton on F(y) = 0, c . (y - y_pred) = 0 (corrector.cc).
  bool Correct(const BVec& y_pred, const BVec& c, const SectionVector& Fq0, const BVec& orient,
               Point* out, Failure* f, bool full = false);

  // P(z) at p, without DP.
  bool Plain(const SectionVector& z, double p, SectionVector* out, Failure* f,
             double* input_work = nullptr);

  // Continues from `start` with its tangent oriented along the leg (step_control.cc). `sign`
  // is +1 for legs whose arclength counts up (toward `to`), -1 for the backward leg.
  void RunLeg(const Point& start, int sign, Leg* leg);

  // The gait figures of a point.
  GaitFigures Figures(const Point& pt);

 private:
  // The state of a leg between two steps (step_control.cc).
  struct Walk {
    Point base;  // the last accepted point (at first the leg's start)
    Point prev;  // the point before base, when has_prev (the predictor's curvature)
    bool has_prev = false;
    double h = 0.0;  // the next step's length in q
  };

  // How one attempt at a step came out: the leg goes on, or it ends (RunLeg records the end).
  struct StepResult {
    enum Kind {
      kGoOn,         // a point was accepted, or the step is retried with a new length
      kStopped,      // the end is recorded: an event in stop_at was located (HandleEvents),
                     // or the leg ended by grazing (EndGrazing)
      kEnded,        // the leg ends at its last point: `termination`, `message`
      kPhysicalEnd,  // the step fails within `bracket` beyond the last point: `failure`
    };
    Kind kind = kGoOn;
    BranchTermination termination = BranchTermination::kNotRun;
    std::string message;
    double bracket = 0.0;
    Failure failure;  // for kPhysicalEnd
  };

  // What LocateBoundary found.
  struct Boundary {
    bool ended = false;  // the branch ends within `bracket` beyond `last`
    bool moved = false;  // `last` is a new point on the branch
    Point last;
    double bracket = 0.0;
    Failure failure;
  };

  // The map along the branch (continuer.cc).
  double Param(double q) const;
  void SetStart(double p);
  BVec Make(const SectionVector& z, double p) const;
  bool SetP(double p, Failure* f);
  bool Evaluate(const BVec& y, Point* pt, Failure* f, bool with_dp = true);
  bool ComputeFq(Point* pt, Failure* f);
  void Analyse(Point* pt) const;

  // The corrector (corrector.cc).
  bool CorrectFrom(const BVec& y_start, const BVec& y_pred, const BVec& c, const SectionVector& Fq0,
                   const BVec& orient, Point* out, Failure* f, bool full = false);
  void Directions(const Point& base, BVec* d, BVec* c) const;
  bool PointAt(const Point& base, double s, Point* out, Failure* f, const Point* prev = nullptr);
  bool PointAtBound(const Point& base, const BVec& beyond, double qb, Point* out, Failure* f);
  double Distance(const Point& base, const Point& p) const;
  double Sign() const { return sign_; }

  // The steps of a leg (step_control.cc).
  StepResult TakeStep(Walk* w, Leg* leg);
  bool Advance(const Walk& w, Point* next, std::optional<double>* bound, Failure* f);
  StepResult AfterFailure(Walk* w, const Failure& f, Leg* leg);
  StepResult AfterPoint(Walk* w, Point next, std::optional<double> bound, Leg* leg);
  void AdaptStep(int iterations, double* h) const;
  void Accept(Point pt, Leg* leg);
  // A reason when the gait at pt has degenerated to standing still (degenerate_fraction).
  std::optional<std::string> Degenerate(const Point& pt) const;
  void End(Leg* leg, const Point& last, BranchTermination t, std::string message);

  // Events and the boundary of the branch (event_location.cc).
  bool HandleEvents(const Point& base, const Point& next, double s_next, Leg* leg);
  bool Locate(const Point& base, const Point& next, double s1, int k, BranchEvent* out);
  BranchEvent EventAt(BranchEventType type, const Point& pt);
  Boundary LocateBoundary(const Point& base, double h, const Failure& failure);
  void EndPhysical(Leg* leg, const Point& last, double bracket, const Failure& failure);
  // Ends the leg at the grazing beyond `last` and returns true when the leg's gaits (from
  // `start`) show it and either `failure`'s step ran past the last gait's heel strike or,
  // with no failure, the step length h has stalled (event_location.cc).
  bool EndGrazing(Leg* leg, const Point& start, const Point& last, const Failure* failure,
                  double h = 0.0);
  GaitFigures ExtrapolatedFigures(const GrazingEstimate& g,
                                  const std::vector<const Point*>& points);

  std::unique_ptr<ReturnMap> map_;
  const ContinuationOptions& o_;
  BranchSummary* summary_;
  ParameterInfo info_;
  int n_ = 0;
  double sigma_ = 1.0, h0_ = 0.0, hmax_ = 0.0, hmin_ = 0.0, qlo_ = 0.0, qhi_ = 0.0;
  double fd_step_ = 0.0;
  double current_p_ = 0.0;
  double start_ = std::numeric_limits<double>::quiet_NaN();
  // The leg's start: its tangent's p-component (natural continuation's fold test) and its
  // speed and step length (the scale of a degenerate gait).
  double leg_start_tp_ = 1.0, start_speed_ = 0.0, start_step_length_ = 0.0;
  const Point* leg_start_ = nullptr;  // the start of the leg being run
  double qstart_ = std::numeric_limits<double>::quiet_NaN();
  int sign_ = 1;
};

// Throws std::invalid_argument for options that are bad in themselves or for `map` (unknown
// parameter, from/to outside its range, a guess of the wrong size); continuation_options.cc.
void CheckAgainstMap(const ReturnMap& map, const ContinuationOptions& o);

// The drivers' common parts (branch.cc).
// A summary with the options' label, parameter, interval, start (NaN: from) and method.
BranchSummary NewSummary(const ContinuationOptions& o);
// A branch that ends before its first point: termination, message and its one event at p.
void EndAtStart(BranchSummary* s, BranchTermination t, double p, std::string message);
// The progress report of a branch's first point.
void ReportStart(const ContinuationOptions& o, const Point& start);
// Fills the summary's points (their figures computed by c, in branch order), events and
// terminations from the legs: the backward leg reversed, the start, the forward leg.
void Assemble(Continuer& c, const Point& start, const Leg& back, const Leg& fwd, BranchSummary* s);
double SecondsSince(Clock::time_point t0);

}  // namespace gaitcont::internal
