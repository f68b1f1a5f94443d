// How one step of a hybrid walker ends.
//
// An outcome is one of a set of kinds, each with a name (it appears in every table, CSV and
// JSON: "heel_strike", "fall", ...), whether it is physical (a property of the walker that
// ends a branch of gaits: it fell, its controller became singular) or numerical, and a
// one-line description. The core knows the kinds every walker shares (below); a model adds
// its own by defining an OutcomeKind and returning StepOutcome(kind) from FailureOutcome(k),
// without an edit of the library:
//
//   inline constexpr gaitcont::OutcomeKind kScuff{"scuff", true, "the swing foot hit the floor"};
//   gaitcont::StepOutcome FailureOutcome(int) const { return gaitcont::StepOutcome(kScuff); }
//
// Two outcomes are equal when their kinds have the same name, so a kind defined in a plugin
// compares equal to the same kind defined elsewhere.
#pragma once

#include <iosfwd>
#include <string_view>

namespace gaitcont {

struct OutcomeKind {
  std::string_view name;         // lower_snake_case, unique among the kinds a program meets
  bool physical = false;         // ends a branch as a property of the walker
  std::string_view description;  // one line, for users
};

// The kinds the core itself produces, and the ones most walkers share.
namespace outcome_kinds {
inline constexpr OutcomeKind kHeelStrike{"heel_strike", false,
                                         "the guard was crossed in the armed direction: a "
                                         "completed step"};
inline constexpr OutcomeKind kControllerSingularity{
    "singularity", true, "the control law became singular (the seed walker: thetadot_H <= 0)"};
inline constexpr OutcomeKind kFall{"fall", true, "the walker fell"};
inline constexpr OutcomeKind kNoHeelStrike{"no_heel_strike", true,
                                           "no heel strike before the time limit"};
// Named by a continuation, never by one step: the gaits' heel strike turns tangential, and
// beyond, the swing foot misses the ground (continuation/grazing.h).
inline constexpr OutcomeKind kGrazing{"grazing", true,
                                      "the heel strike turned tangential: the swing foot only "
                                      "grazes the ground, and beyond it misses it"};
inline constexpr OutcomeKind kNonFinite{"non_finite", false, "the state became NaN or infinite"};
inline constexpr OutcomeKind kIntegratorFailure{
    "integrator_failure", false, "the step size underflowed or the integrator gave up"};
inline constexpr OutcomeKind kInterrupted{"interrupted", false,
                                          "stopped on request (Ctrl-C, KeyboardInterrupt)"};
}  // namespace outcome_kinds

class StepOutcome {
 public:
  constexpr StepOutcome() noexcept : kind_(&outcome_kinds::kHeelStrike) {}
  constexpr explicit StepOutcome(const OutcomeKind& kind) noexcept : kind_(&kind) {}

  static const StepOutcome kHeelStrike;
  static const StepOutcome kControllerSingularity;
  static const StepOutcome kFall;
  static const StepOutcome kNoHeelStrike;
  static const StepOutcome kGrazing;
  static const StepOutcome kNonFinite;
  static const StepOutcome kIntegratorFailure;
  static const StepOutcome kInterrupted;

  constexpr std::string_view name() const { return kind_->name; }
  constexpr bool physical() const { return kind_->physical; }
  constexpr std::string_view description() const { return kind_->description; }
  constexpr const OutcomeKind& kind() const { return *kind_; }

  friend constexpr bool operator==(StepOutcome a, StepOutcome b) {
    return a.kind_ == b.kind_ || a.kind_->name == b.kind_->name;
  }

 private:
  const OutcomeKind* kind_;  // static storage: the core's, a model's or a plugin's
};

inline constexpr StepOutcome StepOutcome::kHeelStrike{outcome_kinds::kHeelStrike};
inline constexpr StepOutcome StepOutcome::kControllerSingularity{
    outcome_kinds::kControllerSingularity};
inline constexpr StepOutcome StepOutcome::kFall{outcome_kinds::kFall};
inline constexpr StepOutcome StepOutcome::kNoHeelStrike{outcome_kinds::kNoHeelStrike};
inline constexpr StepOutcome StepOutcome::kGrazing{outcome_kinds::kGrazing};
inline constexpr StepOutcome StepOutcome::kNonFinite{outcome_kinds::kNonFinite};
inline constexpr StepOutcome StepOutcome::kIntegratorFailure{outcome_kinds::kIntegratorFailure};
inline constexpr StepOutcome StepOutcome::kInterrupted{outcome_kinds::kInterrupted};

// The outcome's name: "heel_strike", "fall", "singularity", a model's own kind's name ...
inline std::string_view ToString(StepOutcome outcome) { return outcome.name(); }
std::ostream& operator<<(std::ostream& os, StepOutcome outcome);

// True for every outcome except a heel strike.
inline bool IsFailure(StepOutcome outcome) { return !(outcome == StepOutcome::kHeelStrike); }

}  // namespace gaitcont
