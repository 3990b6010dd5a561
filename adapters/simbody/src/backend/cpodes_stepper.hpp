// wbgrasp::simbody, C++17 backend: the world's time stepper, SimTK::CPodes (BDF, Newton) driven
// directly instead of through SimTK::CPodesIntegrator.
//
// Why not CPodesIntegrator: it hands every trial state to the system with updY(), which
// invalidates Position, so each velocity column of CPodes' finite-difference Jacobian is realized
// from Position although only a u changed (about half of a humanoid's columns); it may step past
// and a restart returns once at the start without stepping. This driver writes only u when the
// trial state's q is bitwise the accepted one's (the evaluation restarts from Velocity), and swaps
// the auto-update discrete variables (the friction anchors, the mesh contact tracker's cache) at
// every accepted step, after realizing the accepted state there.
//
// By default, like CPodesIntegrator, it steps freely and interpolates back to a report time it
// passed; an interpolated state carries the advanced step's discrete variables (its contacts are
// right, its friction anchors those of the step after). Stopping at every report instead
// (Settings::interpolate false) took 2-4x the internal steps on the humanoid's scenes (measured).
#pragma once

#include <Simbody.h>

#include <memory>

namespace wbgrasp::simbody::bridge::detail {

/// Counters since construction (restarts included).
struct StepperCounts {
  long steps = 0;                 ///< accepted internal steps
  long error_test_failures = 0;   ///< steps CPodes' local error test rejected
  long convergence_failures = 0;  ///< steps whose Newton iteration did not converge
  long jacobians = 0;             ///< finite-difference Jacobians built
  long evaluations = 0;           ///< realizations to Acceleration (trial states and accepted states)
};

/// CPodes BDF/Newton on one Simbody system, dense LAPACK Jacobian, the system's q projection (unit
/// quaternions) after every step. A Newton iteration that has not converged within
/// Settings::newton_iterations on an old Jacobian makes CPodes build a new one (one evaluation per
/// state variable).
class CPodesStepper {
 public:
  struct Settings {
    double accuracy = 1e-3;  ///< relative tolerance; the absolute one is a tenth of it
    int internal_step_limit = 100000000;
    double max_step = 0;               ///< s; 0: no limit
    int newton_iterations = 3;         ///< per step, before a convergence failure (CPodes' default 3)
    double newton_coefficient = 0.01;  ///< CPodes' Newton convergence coefficient (Simbody's 0.01)
    /// Step freely and interpolate back to report times (true), or stop at each (false); see
    /// WorldSettings::interpolate_reports.
    bool interpolate = true;
  };

  CPodesStepper(const SimTK::MultibodySystem& system, const Settings& settings);
  ~CPodesStepper();
  CPodesStepper(const CPodesStepper&) = delete;
  CPodesStepper& operator=(const CPodesStepper&) = delete;

  /// Starts again from `s` (a first-order step, a fresh Jacobian). `s` is copied, projected and
  /// realized to Acceleration.
  void initialize(const SimTK::State& s);

  /// Advances towards `t_report` (> time()) by one internal step, or to `t_report` itself when the
  /// last step already passed it (state() is then interpolated there). Throws std::runtime_error
  /// when CPodes fails (the state stays where it was).
  void step(double t_report);

  double time() const { return state().getTime(); }

  /// The last accepted step's time (>= time()): a change of the forces that is to stay continuous
  /// takes effect from here, since CPodes has already integrated up to it with the forces before.
  double advanced_time() const { return state_.getTime(); }

  /// The present state: the last accepted step's, or interpolated back to the report time it passed.
  const SimTK::State& state() const { return interpolated_ ? report_ : state_; }

  /// For changes that keep the forces continuous in time (servo targets ramped from where they
  /// are, read by the force elements from outside the State): the caches are invalidated, and the
  /// integrator goes on without a restart.
  void invalidate_dynamics();

  StepperCounts counts() const;

 private:
  class Rhs;
  void advance(double t_report);  ///< one internal step of CPodes from the accepted state
  void read_cpodes_counts(StepperCounts& into) const;

  const SimTK::MultibodySystem& system_;
  Settings settings_;
  // One state for the accepted step and every trial evaluation: the evaluations see the discrete
  // variables (friction anchors) of the last accepted step, and a trial that changes only u
  // leaves the Position cache of the state before it.
  mutable SimTK::State state_;
  std::unique_ptr<Rhs> rhs_;
  std::unique_ptr<SimTK::CPodes> cpodes_;
  SimTK::Vector y_, ydot_, y_accepted_;
  SimTK::State report_;  ///< state() when interpolated_
  bool interpolated_ = false;
  StepperCounts before_;  ///< CPodes' counters of the CPodes objects of earlier restarts
  mutable long evaluations_ = 0;
};

}  // namespace wbgrasp::simbody::bridge::detail
